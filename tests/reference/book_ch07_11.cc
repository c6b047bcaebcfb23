// An independent check of chapters 7-12: the book's path tracer in 32-bit floats, written from
// the formulas in shared/book-scenes.md, with its own drand48-style generator (the 48-bit LCG
// x <- 0x5DEECE66D x + 0xB mod 2^48, one stream for the whole image as the book's program has).
//
// Usage: book_ch07_11 SCENE NX NY SAMPLES SEED
//   SCENE: 7, 8, 9, 10-fov, 10-look-at, 10-zoom, 11 or 12 (the cover, laid out from the
//   generator at state 0 as the book's program does; SEED then restarts it for the sampling).
// Prints, for each pixel from the top row down and left to right, the mean linear colour (before
// gamma) and the unbiased sample variance of each channel: "r g b var_r var_g var_b".
// Sums are kept in double so that the only float32 arithmetic is the book's own per sample.
//
// Compiled with -DIMAGE it prints instead the picture a learner's program writes, the book's P3
// (gamma 2 and int(255.99 c); scene 6, chapter 6's antialiased normals, is linear), for the check
// tool's tests. A learner's mistakes are compile-time switches there (see LEARNER_* below); each
// changes one thing, written here independently of the check that must name it.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>
#include <vector>

static uint64_t state;
static double drnd() {
    state = (0x5DEECE66DULL * state + 0xB) & ((1ULL << 48) - 1);
    return double(state) / double(1ULL << 48);
}
static float rnd() { return float(drnd()); }

struct V { float x, y, z; };
static V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
static V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
static V operator-(V a) { return {-a.x, -a.y, -a.z}; }
static V operator*(float t, V a) { return {t * a.x, t * a.y, t * a.z}; }
static V operator*(V a, V b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
static float dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static float len(V a) { return std::sqrt(dot(a, a)); }
static V unit(V a) { return (1.0f / len(a)) * a; }
static V cross(V a, V b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

static V in_unit_sphere() {
    V p;
    do { p = 2.0f * V{rnd(), rnd(), rnd()} - V{1, 1, 1}; } while (dot(p, p) >= 1.0f);
    return p;
}
static V in_unit_disk() {
    V p;
    do { p = 2.0f * V{rnd(), rnd(), 0} - V{1, 1, 0}; } while (dot(p, p) >= 1.0f);
    return p;
}

enum Kind { NONE, MATTE, METAL, GLASS };
struct Ball { V c; float r; Kind kind; V albedo; float param; };
struct Hit { float t; V p, n; const Ball *b; };

static bool hit(const std::vector<Ball> &w, V o, V d, float tmin, float tmax, Hit &h) {
    bool any = false;
    for (const Ball &b : w) {
        V oc = o - b.c;
        float a = dot(d, d), hb = dot(oc, d), c = dot(oc, oc) - b.r * b.r;
        float disc = hb * hb - a * c;
        if (disc <= 0) continue;
        float roots[2] = {(-hb - std::sqrt(disc)) / a, (-hb + std::sqrt(disc)) / a};
        for (float t : roots) {
            if (t > tmin && t < tmax) {
                tmax = t;
                h.t = t;
                h.p = o + t * d;
                h.n = (1.0f / b.r) * (h.p - b.c);
                h.b = &b;
                any = true;
                break;
            }
        }
    }
    return any;
}

static V sky(V d) {
#ifdef LEARNER_RAW_SKY
    float t = 0.5f * (d.y + 1.0f);
#else
    float t = 0.5f * (unit(d).y + 1.0f);
#endif
    return (1.0f - t) * V{1, 1, 1} + t * V{0.5f, 0.7f, 1.0f};
}

static V reflect(V v, V n) { return v - 2.0f * dot(v, n) * n; }

// The diffuse bounce's offset from the normal: the book's point in the unit ball, or a
// learner's point on the unit sphere (exact Lambertian) or hemisphere direction.
static V diffuse(V n) {
#if defined(LEARNER_LAMBERT)
    return unit(in_unit_sphere());
#elif defined(LEARNER_HEMISPHERE)
    V d = unit(in_unit_sphere());
    return (dot(d, n) < 0 ? -d : d) - n;
#else
    (void)n;
    return in_unit_sphere();
#endif
}

#ifdef LEARNER_ACNE
static const float TMIN = 0.0f;
#else
static const float TMIN = 0.001f;
#endif

static bool refract(V v, V n, float ratio, V &out) {
    V u = unit(v);
    float dt = dot(u, n);
    float disc = 1.0f - ratio * ratio * (1.0f - dt * dt);
    if (disc <= 0) return false;
    out = ratio * (u - dt * n) - std::sqrt(disc) * n;
    return true;
}

static float schlick(float cosine, float n) {
    float r0 = (1 - n) / (1 + n);
    r0 = r0 * r0;
    return r0 + (1 - r0) * std::pow(1 - cosine, 5.0f);
}

// Chapter 7: no depth limit, half the light kept per bounce.
static V color7(const std::vector<Ball> &w, V o, V d) {
    Hit h;
    if (!hit(w, o, d, TMIN, 1e30f, h)) return sky(d);
    V target = h.p + h.n + diffuse(h.n);
    return 0.5f * color7(w, h.p, target - h.p);
}

static bool scatter(const Hit &h, V d, V &att, V &out) {
    const Ball &b = *h.b;
    if (b.kind == MATTE) {
        att = b.albedo;
        out = h.p + h.n + diffuse(h.n) - h.p;
        return true;
    }
    if (b.kind == METAL) {
        float fuzz = b.param < 1 ? b.param : 1;
        out = reflect(unit(d), h.n) + fuzz * in_unit_sphere();
        att = b.albedo;
        return dot(out, h.n) > 0;
    }
    float n = b.param;
    V outward, refracted;
    float ratio, cosine;
    att = {1, 1, 1};
    if (dot(d, h.n) > 0) {
        outward = -h.n;
        ratio = n;
        cosine = n * dot(d, h.n) / len(d);
    } else {
        outward = h.n;
        ratio = 1.0f / n;
        cosine = -dot(d, h.n) / len(d);
    }
    float p_reflect = refract(d, outward, ratio, refracted) ? schlick(cosine, n) : 1.0f;
    out = rnd() < p_reflect ? reflect(d, h.n) : refracted;
    return true;
}

static V color(const std::vector<Ball> &w, V o, V d, int depth) {
    Hit h;
    if (!hit(w, o, d, TMIN, 1e30f, h)) return sky(d);
    V att, out;
    if (depth < 50 && scatter(h, d, att, out)) return att * color(w, h.p, out, depth + 1);
    return {0, 0, 0};
}

// Chapter 12: the cover. Each draw is named and sequenced, in the order the book's compiler
// evaluated the arguments (right to left), and stored as float as its classes store it.
static std::vector<Ball> cover() {
    std::vector<Ball> w = {{{0, -1000, 0}, 1000, MATTE, {0.5f, 0.5f, 0.5f}, 0}};
    for (int a = -11; a < 11; a++) {
        for (int b = -11; b < 11; b++) {
            double m = drnd();
            double dz = drnd();
            double dx = drnd();
            V c{float(a + 0.9 * dx), 0.2f, float(b + 0.9 * dz)};
            if (len(c - V{4, 0.2f, 0}) <= 0.9f) continue;
            if (m < 0.8) {
                double z1 = drnd(), z2 = drnd(), y1 = drnd(), y2 = drnd(), x1 = drnd(),
                       x2 = drnd();
                w.push_back({c, 0.2f, MATTE, {float(x1 * x2), float(y1 * y2), float(z1 * z2)}, 0});
            } else if (m < 0.95) {
                double f = drnd(), z = drnd(), y = drnd(), x = drnd();
                V albedo{float(0.5 * (1 + x)), float(0.5 * (1 + y)), float(0.5 * (1 + z))};
                w.push_back({c, 0.2f, METAL, albedo, float(0.5 * f)});
            } else {
                w.push_back({c, 0.2f, GLASS, {}, 1.5f});
            }
        }
    }
    w.push_back({{0, 1, 0}, 1, GLASS, {}, 1.5f});
    w.push_back({{-4, 1, 0}, 1, MATTE, {0.4f, 0.2f, 0.1f}, 0});
    w.push_back({{4, 1, 0}, 1, METAL, {0.7f, 0.6f, 0.5f}, 0});
    return w;
}

// The learner's file, top row first as the book writes it, with the learner's mistakes.
static void write_image(const std::vector<V> &p, int nx, int ny, bool gamma) {
#ifdef LEARNER_WRAP
    std::printf("P6\n%d %d\n255\n", nx, ny);
#else
    std::printf("P3\n%d %d\n255\n", nx, ny);
#endif
    for (int y = 0; y < ny; y++) {
        for (int x = 0; x < nx; x++) {
#ifdef LEARNER_UPSIDE_DOWN
            int row = ny - 1 - y;
#else
            int row = y;
#endif
#ifdef LEARNER_MIRRORED
            int col = nx - 1 - x;
#else
            int col = x;
#endif
            V c = p[row * nx + col];
            float ch[3] = {c.x, c.y, c.z};
            int out[3];
            for (int k = 0; k < 3; k++) {
                float v = ch[k];
#ifndef LEARNER_NO_GAMMA
                if (gamma) v = std::sqrt(v);
#endif
#ifdef LEARNER_DOUBLE_GAMMA
                v = std::sqrt(v);
#endif
#if defined(LEARNER_WRAP) || defined(LEARNER_WRAP_TEXT)
                out[k] = int(256 * v);
#else
                out[k] = int(255.99f * v);
#endif
            }
#ifdef LEARNER_BGR
            std::swap(out[0], out[2]);
#endif
#ifdef LEARNER_WRAP
            for (int k = 0; k < 3; k++) std::putchar((unsigned char)out[k]);
#else
            std::printf("%d %d %d\n", out[0], out[1], out[2]);
#endif
        }
    }
}

struct Cam { V origin, llc, hor, ver, u, v; float lens; };

static Cam look(V from, V at, V vup, float vfov, float aspect, float aperture, float focus) {
    float hh = std::tan(vfov * float(M_PI) / 180.0f / 2.0f), hw = aspect * hh;
    V w = unit(from - at), u = unit(cross(vup, w)), v = cross(w, u);
    return {from, from - hw * focus * u - hh * focus * v - focus * w, 2.0f * hw * focus * u,
            2.0f * hh * focus * v, u, v, aperture / 2.0f};
}

int main(int argc, char **argv) {
    if (argc != 6) { std::fprintf(stderr, "usage: SCENE NX NY SAMPLES SEED\n"); return 2; }
    const char *scene = argv[1];
    int nx = std::atoi(argv[2]), ny = std::atoi(argv[3]), ns = std::atoi(argv[4]);
    state = std::strtoull(argv[5], nullptr, 10);
    std::vector<Ball> w;
    V ground_c{0, -100.5f, -1};
    Cam cam{{0, 0, 0}, {-2, -1, -1}, {4, 0, 0}, {0, 2, 0}, {1, 0, 0}, {0, 1, 0}, 0};
#ifdef LEARNER_BOOK_ASPECT
    // A learner who kept the book's 2:1 (3:2 for the cover) whatever nx and ny are.
    float aspect = !std::strcmp(scene, "12") ? 1.5f : 2.0f;
#else
    float aspect = float(nx) / float(ny);
#endif
    bool ch7 = !std::strcmp(scene, "7");
    bool ch6 = !std::strcmp(scene, "6");
    if (ch6 || ch7) {
        w = {{{0, 0, -1}, 0.5f, NONE, {}, 0}, {ground_c, 100, NONE, {}, 0}};
    } else if (!std::strcmp(scene, "8")) {
#ifdef LISTED_ALBEDO
        // The centre sphere as chapter 8's listing prints it; the pictures show it pink.
        w = {{{0, 0, -1}, 0.5f, MATTE, {0.1f, 0.2f, 0.5f}, 0},
#else
        w = {{{0, 0, -1}, 0.5f, MATTE, {0.8f, 0.3f, 0.3f}, 0},
#endif
             {ground_c, 100, MATTE, {0.8f, 0.8f, 0.0f}, 0},
             {{1, 0, -1}, 0.5f, METAL, {0.8f, 0.6f, 0.2f}, 1.0f},
             {{-1, 0, -1}, 0.5f, METAL, {0.8f, 0.8f, 0.8f}, 0.3f}};
    } else if (!std::strcmp(scene, "10-fov")) {
        float r = std::cos(float(M_PI) / 4);
        w = {{{-r, 0, -1}, r, MATTE, {0, 0, 1}, 0}, {{r, 0, -1}, r, MATTE, {1, 0, 0}, 0}};
        float hh = std::tan(90.0f * float(M_PI) / 180.0f / 2.0f), hw = aspect * hh;
        cam.llc = {-hw, -hh, -1};
        cam.hor = {2 * hw, 0, 0};
        cam.ver = {0, 2 * hh, 0};
    } else if (!std::strcmp(scene, "12")) {
        uint64_t seed = state;
        state = 0;
        w = cover();
        if (w.size() != 485) { std::fprintf(stderr, "cover has %zu spheres\n", w.size()); return 1; }
        state = seed;
        cam = look({13, 2, 3}, {0, 0, 0}, {0, 1, 0}, 20, aspect, 0.1f, 10);
    } else {
        w = {{{0, 0, -1}, 0.5f, MATTE, {0.1f, 0.2f, 0.5f}, 0},
             {ground_c, 100, MATTE, {0.8f, 0.8f, 0.0f}, 0},
             {{1, 0, -1}, 0.5f, METAL, {0.8f, 0.6f, 0.2f}, 0.3f},
             {{-1, 0, -1}, 0.5f, GLASS, {}, 1.5f},
             {{-1, 0, -1}, -0.45f, GLASS, {}, 1.5f}};
        V up{0, 1, 0};
        if (!std::strcmp(scene, "10-look-at")) {
            cam = look({-2, 2, 1}, {0, 0, -1}, up, 90, aspect, 0, 1);
        } else if (!std::strcmp(scene, "10-zoom")) {
            cam = look({-2, 2, 1}, {0, 0, -1}, up, 20, aspect, 0, 1);
        } else if (!std::strcmp(scene, "11")) {
            V from{3, 3, 2}, at{0, 0, -1};
            cam = look(from, at, up, 20, aspect, 2.0f, len(from - at));
        } else if (std::strcmp(scene, "9")) {
            std::fprintf(stderr, "unknown scene %s\n", scene);
            return 2;
        }
    }
    std::vector<V> picture;
    for (int j = ny - 1; j >= 0; j--) {
        for (int i = 0; i < nx; i++) {
            double sum[3] = {0, 0, 0}, sq[3] = {0, 0, 0};
            for (int s = 0; s < ns; s++) {
                float u = float(i + rnd()) / float(nx);
                float v = float(j + rnd()) / float(ny);
                // The pinhole cameras draw no lens point, as the book's before chapter 11.
                V rd = cam.lens > 0 ? cam.lens * in_unit_disk() : V{0, 0, 0};
                V off = rd.x * cam.u + rd.y * cam.v;
                V o = cam.origin + off;
                V d = cam.llc + u * cam.hor + v * cam.ver - cam.origin - off;
                V c;
                if (ch6) {
                    Hit h;
                    c = hit(w, o, d, 0.0f, 1e30f, h) ? 0.5f * (h.n + V{1, 1, 1}) : sky(d);
                } else {
                    c = ch7 ? color7(w, o, d) : color(w, o, d, 0);
                }
                float ch[3] = {c.x, c.y, c.z};
                for (int k = 0; k < 3; k++) { sum[k] += ch[k]; sq[k] += double(ch[k]) * ch[k]; }
            }
            double m[3], var[3];
            for (int k = 0; k < 3; k++) {
                m[k] = sum[k] / ns;
                var[k] = (sq[k] - ns * m[k] * m[k]) / (ns - 1);
                if (var[k] < 0) var[k] = 0;
            }
#ifdef IMAGE
            picture.push_back(V{float(m[0]), float(m[1]), float(m[2])});
#else
            std::printf("%.9g %.9g %.9g %.9g %.9g %.9g\n", m[0], m[1], m[2], var[0], var[1],
                        var[2]);
#endif
        }
    }
#ifdef IMAGE
    write_image(picture, nx, ny, !ch6);
#endif
}
