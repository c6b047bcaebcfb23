// An independent check of the later editions: every numbered image of Ray Tracing in One
// Weekend v3.2.3 (2020) and v4 (2023-24, its `release` text) that a reader's program renders
// whole, written from the editions' texts and docs/editions/stages.md (not from the project's
// Rust, nor from the authors' programs), with its own copy of glibc's rand().
//
// Usage: editions EDITION IMAGE NX NY SAMPLES SEED
//   EDITION v3 or v4, IMAGE the edition's own number (v3 1-12, 14-21; v4 1-14, 16-23).
//   Writes the P3 file the edition's listing for that image writes to stdout: its row order,
//   pixel mapping, camera, methods and levels. Images 1-5 take one ray a pixel (SAMPLES unused).
//   The cover (v3 21, v4 23) is laid out from the unseeded generator as the programs do; SEED
//   then restarts it (srand(SEED)) for the sampling, or with SEED 0 the stream just goes on, as
//   in the programs. The other images are sampled from srand(SEED) (0: unseeded).
// Usage: editions EDITION IMAGE layout  prints the cover's spheres as docs/editions/layouts/;
//        editions rand N  prints the generator's first N values as crt_rand.cc the C library's.
//
// -DREAL_FLOAT does all per-sample arithmetic in float, as a float program would.
// A learner's mistakes are compile-time switches (-DLEARNER_*, listed at `Mistakes` below), each
// one change, written here independently of the check that must name it.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#ifdef REAL_FLOAT
typedef float real;
#else
typedef double real;
#endif

// glibc's rand() (TYPE_3): r0 = seed, r_i = 16807 r_{i-1} mod (2^31 - 1) for i < 31,
// r_31..33 = r_0..2, then r_i = r_{i-31} + r_{i-3} mod 2^32; the k-th value is r_{k+344} >> 1.
// Written out so the program draws the same numbers on any C library.
static uint32_t ring[31];
static int front;
static void crt_srand(uint32_t seed) {
    uint32_t r[34];
    r[0] = seed ? seed : 1;  // glibc takes srand(0) as srand(1)
    for (int i = 1; i < 31; i++) r[i] = uint32_t(16807ull * r[i - 1] % 2147483647ull);
    for (int i = 31; i < 34; i++) r[i] = r[i - 31];
    for (int k = 0; k < 31; k++) ring[k] = r[3 + k];  // r_{n-31} .. r_{n-1} for n = 34
    front = 0;
    for (int i = 0; i < 310; i++) {  // r_34 .. r_343 are thrown away
        ring[front] += ring[(front + 28) % 31];
        front = (front + 1) % 31;
    }
}
static int crt_rand() {
    uint32_t w = ring[front] += ring[(front + 28) % 31];
    front = (front + 1) % 31;
    return int(w >> 1);
}
// The editions' random_double(): rand() / (RAND_MAX + 1.0), a double; a float program keeps it
// as float (which can round the largest values up to 1).
static double drnd() { return crt_rand() / (2147483647 + 1.0); }
static real rnd() { return real(drnd()); }
static real rnd(real lo, real hi) { return lo + (hi - lo) * rnd(); }

struct V { real x, y, z; };
static V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
static V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
static V operator-(V a) { return {-a.x, -a.y, -a.z}; }
static V operator*(real t, V a) { return {t * a.x, t * a.y, t * a.z}; }
static V operator*(V a, V b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
static V operator/(V a, real t) { return (1 / t) * a; }
static real dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static real len(V a) { return std::sqrt(dot(a, a)); }
static V unit(V a) { return a / len(a); }
static V cross(V a, V b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
static const real INF = std::numeric_limits<real>::infinity();
static const real PI = real(3.1415926535897932385);

// vec3(random_double(-1,1), x3): g++ evaluates the arguments right to left, z first.
static V in_unit_sphere() {
    for (;;) {
        real z = rnd(-1, 1), y = rnd(-1, 1), x = rnd(-1, 1);
        V p{x, y, z};
        if (dot(p, p) < 1) return p;
    }
}
static V unit_vector() { return unit(in_unit_sphere()); }
static V in_unit_disk() {
    for (;;) {
        real y = rnd(-1, 1), x = rnd(-1, 1);
        V p{x, y, 0};
        if (dot(p, p) < 1) return p;
    }
}
static V reflect(V v, V n) { return v - 2 * dot(v, n) * n; }
static V refract(V uv, V n, real ratio) {
    real c = std::fmin(dot(-uv, n), real(1));
    V perp = ratio * (uv + c * n);
    return perp + (-std::sqrt(std::fabs(1 - dot(perp, perp)))) * n;
}

enum Kind { MATTE, METAL, GLASS };
struct Ball { V c; real r; Kind kind; V albedo; real param; };  // param: fuzz or index
struct Hit { real t; V p, n; bool front; const Ball *b; };

// What an image's listing computes: its picture, bounce, hit test, metal, glass and levels.
enum Picture { GRADIENT, SKY, RED, NORMAL_SPHERE, NORMALS, DIFFUSE, MATERIALS };
enum Bounce { IN_BALL, HEMISPHERE, LAMBERTIAN };
enum Fuzz { NO_FUZZ, FUZZ_IN_BALL, FUZZ_UNIT };
enum Glass { ALWAYS_REFRACT, TIR, SCHLICK };
enum Levels { FINE, CLAMPED, GAMMA };
enum View { FIXED, FOV, LOOK_AT, LENS };
struct Stage {
    Picture pic;
    Bounce bounce;
    real t_min;
    Fuzz fuzz;
    bool absorbs;  // a metal's reflection below the surface is absorbed
    Glass glass;
    int depth;     // 0: no limit
    Levels levels;
    View view;
    real k;        // the diffuse chapter's kept fraction (0.5, v4's gamut 0.1)
};

static bool v4;
static Stage st;
static std::vector<Ball> world;

// sphere::hit over the list, closest first. v4 accepts t_min < t < t_max (interval::surrounds);
// v3.2.3 rejects only root < t_min or root > t_max, so a root of exactly t_min counts.
static bool hit(V o, V d, real tmin, Hit &h) {
    bool any = false;
    real tmax = INF;
    for (const Ball &b : world) {
        V oc = o - b.c;
        real a = dot(d, d), hb = dot(oc, d), c = dot(oc, oc) - b.r * b.r;
        real disc = hb * hb - a * c;
        if (disc < 0) continue;
        real sq = std::sqrt(disc);
        real root = (-hb - sq) / a;
        auto out = [&](real t) { return v4 ? !(tmin < t && t < tmax) : (t < tmin || tmax < t); };
        if (out(root)) {
            root = (-hb + sq) / a;
            if (out(root)) continue;
        }
        tmax = root;
        h.t = root;
        h.p = o + root * d;
        V outward = (h.p - b.c) / b.r;  // a negative radius turns it inwards
        h.front = dot(d, outward) < 0;
        h.n = h.front ? outward : -outward;
        h.b = &b;
        any = true;
    }
    return any;
}

static V sky(V d) {
    real a = real(0.5) * (unit(d).y + 1);
    return (1 - a) * V{1, 1, 1} + a * V{real(0.5), real(0.7), 1};
}

// The diffuse bounce's direction from p about the normal n (v3's listings aim at a target point
// p + ... and subtract p again; v4's add to the normal).
static V diffuse(V p, V n, bool material) {
    Bounce b = st.bounce;
#if defined(LEARNER_IN_BALL_DIFFUSE)
    b = IN_BALL;
#elif defined(LEARNER_HEMISPHERE_DIFFUSE)
    b = HEMISPHERE;
#elif defined(LEARNER_LAMBERTIAN_DIFFUSE)
    b = LAMBERTIAN;
#endif
    V d;
    if (b == HEMISPHERE) {
        // v3 flips a point of the unit ball, v4 a unit vector, to the normal's side.
        V s = v4 ? unit_vector() : in_unit_sphere();
        s = dot(s, n) > 0 ? s : -s;
        d = v4 ? s : (p + s) - p;
    } else {
        V s = b == IN_BALL ? in_unit_sphere() : unit_vector();
        d = v4 || material ? n + s : (p + n + s) - p;
    }
    // The Lambertian material's guard against a direction that cancels out.
    if (material && std::fabs(d.x) < 1e-8 && std::fabs(d.y) < 1e-8 && std::fabs(d.z) < 1e-8)
        d = n;
    return d;
}

static bool scatter(V d, const Hit &h, V &att, V &out) {
    const Ball &b = *h.b;
    if (b.kind == MATTE) {
        att = b.albedo;
        out = diffuse(h.p, h.n, true);
        return true;
    }
    if (b.kind == METAL) {
        att = b.albedo;
#if defined(V4_DEV)
        // The dev text reflects the ray's own direction, not its unit one (its #1340).
        V r = st.fuzz == FUZZ_UNIT ? reflect(d, h.n) : reflect(unit(d), h.n);
#else
        V r = reflect(unit(d), h.n);
#endif
        if (st.fuzz == NO_FUZZ) {  // the first metal listings: v3 absorbs, v4 always scatters
            out = r;
            return !st.absorbs || dot(out, h.n) > 0;
        }
        real fuzz = b.param < 1 ? b.param : 1;
        Fuzz f = st.fuzz;
#if defined(LEARNER_FUZZ_IN_BALL)
        f = FUZZ_IN_BALL;
#elif defined(LEARNER_FUZZ_UNIT_VECTOR)
        f = FUZZ_UNIT;
#endif
        out = r + fuzz * (f == FUZZ_UNIT ? unit_vector() : in_unit_sphere());
        bool absorbs = st.absorbs;
#if defined(LEARNER_FUZZ_NOT_ABSORBED)
        absorbs = false;
#elif defined(LEARNER_FUZZ_ABSORBED)
        absorbs = true;
#endif
        return !absorbs || dot(out, h.n) > 0;
    }
    att = {1, 1, 1};
    real ratio = h.front ? 1 / b.param : b.param;
    V u = unit(d);
    real c = std::fmin(dot(-u, h.n), real(1));
    real s = std::sqrt(1 - c * c);
    bool cannot = ratio * s > 1;
    Glass g = st.glass;
#if defined(LEARNER_GLASS_ALWAYS_REFRACTS)
    g = ALWAYS_REFRACT;
#elif defined(LEARNER_GLASS_WITHOUT_SCHLICK)
    g = TIR;
#elif defined(LEARNER_GLASS_WITH_SCHLICK)
    g = SCHLICK;
#endif
    bool mirror = false;
    if (g == TIR) mirror = cannot;
    if (g == SCHLICK && !cannot) {  // `cannot_refract || ...`: no draw past the critical angle
        real r0 = (1 - ratio) / (1 + ratio);
        r0 = r0 * r0;
        mirror = r0 + (1 - r0) * std::pow(1 - c, real(5)) > rnd();
    } else if (g == SCHLICK) {
        mirror = true;
    }
    out = mirror ? reflect(u, h.n) : refract(u, h.n, ratio);
    return true;
}

// ray_color: black at depth 0 (before the ray is tested), the sky, or the bounce.
static V color(V o, V d, int depth) {
    if (st.depth && depth <= 0) return {0, 0, 0};
    Hit h{};
    real tmin = st.t_min;
#ifdef LEARNER_ACNE
    tmin = 0;
#endif
    if (!hit(o, d, tmin, h)) return sky(d);
    if (st.pic == NORMALS) return real(0.5) * (h.n + V{1, 1, 1});
    if (st.pic == DIFFUSE) return st.k * color(h.p, diffuse(h.p, h.n, false), depth - 1);
    V att, out;
    if (scatter(d, h, att, out)) return att * color(h.p, out, depth - 1);
    return {0, 0, 0};
}

// The images before the world list: a sphere tested with b = 2 oc.d and the full discriminant.
static real sphere_t(V o, V d) {
    V oc = o - V{0, 0, -1};
    real a = dot(d, d), b = 2 * dot(oc, d), c = dot(oc, oc) - real(0.25);
    real disc = b * b - 4 * a * c;
    if (st.pic == RED) return (v4 ? disc >= 0 : disc > 0) ? 1 : -1;
    return disc < 0 ? -1 : (-b - std::sqrt(disc)) / (2 * a);
}
static V early(V o, V d) {
    real t = sphere_t(o, d);
    if (st.pic == RED && t > 0) return {1, 0, 0};
    if (st.pic == NORMAL_SPHERE && t > 0) {
        V n = unit(o + t * d - V{0, 0, -1});
        return real(0.5) * V{n.x + 1, n.y + 1, n.z + 1};
    }
    return sky(d);
}

// The stages as the texts have them (docs/editions/stages.md has each image's sources).
static bool stage(int image, Stage &s) {
    const real M = real(0.001);
    s = {MATERIALS, LAMBERTIAN, M, FUZZ_IN_BALL, true, SCHLICK, 50, GAMMA, FIXED, real(0.5)};
    if (v4) s.fuzz = FUZZ_UNIT;
    auto few = [&](Picture p) { s.pic = p; s.levels = FINE; };
    int i = image;
    if (i == 1) few(GRADIENT);
    else if (i == 2) few(SKY);
    else if (i == 3) few(RED);
    else if (i == 4) few(NORMAL_SPHERE);
    else if (i == 5) few(NORMALS);
    else if (i == 6) { s.pic = NORMALS; s.levels = CLAMPED; }
    else if (!v4) {
        if (i >= 7 && i <= 10) s.pic = DIFFUSE;
        if (i == 7 || i == 8) { s.bounce = IN_BALL; s.t_min = 0; }
        if (i == 7) s.levels = CLAMPED;
        if (i == 10) s.bounce = HEMISPHERE;
        if (i == 11) s.fuzz = NO_FUZZ;
        if (i == 13 || i > 21) return false;
        if (i == 14) s.glass = ALWAYS_REFRACT;
        if (i == 15) s.glass = TIR;
        if (i == 17) s.view = FOV;
        if (i == 18 || i == 19) s.view = LOOK_AT;
        if (i >= 20) s.view = LENS;
    } else {
        if (i >= 7 && i <= 12) s.pic = DIFFUSE;
        if (i <= 9) s.bounce = HEMISPHERE;
        if (i <= 8) s.t_min = 0;
        if (i == 7) s.depth = 0;
        if (i <= 11) s.levels = CLAMPED;
        if (i == 11 || i == 12) s.k = real(0.1);
        if (i == 13) { s.fuzz = NO_FUZZ; s.absorbs = false; }
        if (i == 15 || i > 23) return false;
        if (i == 16) s.glass = ALWAYS_REFRACT;
        if (i == 17) s.glass = TIR;
        if (i == 19) s.view = FOV;
        if (i == 20 || i == 21) s.view = LOOK_AT;
        if (i >= 22) s.view = LENS;
    }
    if (s.pic == NORMALS) s.t_min = 0;  // world.hit(r, 0, infinity) until the diffuse chapter
    return true;
}

static Ball ball(real x, real y, real z, real r, Kind k, V albedo = {}, real param = 0) {
    return {{x, y, z}, r, k, albedo, param};
}

// The final scene, drawn from rnd() in the order g++ evaluates the listing's calls: the centre's
// z offset before its x; a diffuse albedo as two random colours, each z, y, x; a metal's albedo
// (z, y, x) then its fuzz. Kept in double, as the programs keep it, then stored as `real`.
static void cover() {
    world = {ball(0, -1000, 0, 1000, MATTE, {real(0.5), real(0.5), real(0.5)})};
    for (int a = -11; a < 11; a++) {
        for (int b = -11; b < 11; b++) {
            double choose = drnd();
            double z = b + 0.9 * drnd();
            double x = a + 0.9 * drnd();
            double dx = x - 4, dz = z;
            if (std::sqrt(dx * dx + dz * dz) <= 0.9) continue;
            if (choose < 0.8) {
                double c[6];
                for (double &v : c) v = drnd();
                V albedo{real(c[2] * c[5]), real(c[1] * c[4]), real(c[0] * c[3])};
                world.push_back(ball(real(x), real(0.2), real(z), real(0.2), MATTE, albedo));
            } else if (choose < 0.95) {
                double bz = 0.5 + 0.5 * drnd(), by = 0.5 + 0.5 * drnd(), bx = 0.5 + 0.5 * drnd();
                double fuzz = 0 + 0.5 * drnd();  // random_double(0, 0.5)
                world.push_back(ball(real(x), real(0.2), real(z), real(0.2), METAL,
                                     {real(bx), real(by), real(bz)}, real(fuzz)));
            } else {
                world.push_back(ball(real(x), real(0.2), real(z), real(0.2), GLASS, {}, real(1.5)));
            }
        }
    }
    world.push_back(ball(0, 1, 0, 1, GLASS, {}, real(1.5)));
    world.push_back(ball(-4, 1, 0, 1, MATTE, {real(0.4), real(0.2), real(0.1)}));
    world.push_back(ball(4, 1, 0, 1, METAL, {real(0.7), real(0.6), real(0.5)}, 0));
}

static void scene(int i) {
    const V ground{real(0.8), real(0.8), 0};
    int glass_from = v4 ? 16 : 14, cam_from = v4 ? 19 : 17;
#if defined(V4_DEV) || defined(V4_DEV_PICTURE)
    // v4's dev text (its dev branch, 2024-03-25): the centre sphere at z = -1.2; the first glass
    // the left sphere alone; Image 17 an air bubble in water (1/1.33) beside metal of fuzz 1; the
    // hollow sphere an inner one of radius 0.4 and index 0.67, not a negative radius.
    const bool dev = v4;
#else
    const bool dev = false;
#endif
#if defined(V4_DEV_PICTURE)
    // The dev branch's own pictures of Images 16 and 17: the air bubble in both, metal unfuzzed.
    const bool dev_picture = v4;
#else
    const bool dev_picture = false;
#endif
    const real cz = dev ? real(-1.2) : real(-1);
    if (st.pic == NORMALS || st.pic == DIFFUSE) {
        V grey{st.k, st.k, st.k};  // the diffuse chapter keeps k of the light at every bounce
        world = {ball(0, 0, -1, real(0.5), MATTE, grey), ball(0, real(-100.5), -1, 100, MATTE, grey)};
    } else if (i < glass_from) {  // the metal chapter
        bool fuzzed = i == (v4 ? 14 : 12);  // the fuzz image (v3 13, v4 15 are no render)
        real fl = fuzzed ? real(0.3) : 0, fr = fuzzed ? 1 : 0;
        world = {ball(0, real(-100.5), -1, 100, MATTE, ground),
                 ball(0, 0, cz, real(0.5), MATTE, {real(0.7), real(0.3), real(0.3)}),
                 ball(-1, 0, -1, real(0.5), METAL, {real(0.8), real(0.8), real(0.8)}, fl),
                 ball(1, 0, -1, real(0.5), METAL, {real(0.8), real(0.6), real(0.2)}, fr)};
    } else if (i == glass_from && dev) {  // the dev text's first glass: the left sphere alone
        world = {ball(0, real(-100.5), -1, 100, MATTE, ground),
                 ball(0, 0, cz, real(0.5), MATTE, {real(0.1), real(0.2), real(0.5)}),
                 ball(-1, 0, -1, real(0.5), GLASS, {}, dev_picture ? real(1.00 / 1.33) : real(1.5)),
                 ball(1, 0, -1, real(0.5), METAL, {real(0.8), real(0.6), real(0.2)}, dev_picture ? 0 : 1)};
    } else if (i == glass_from) {  // the first glass: centre and left glass, right fuzz 1
        world = {ball(0, real(-100.5), -1, 100, MATTE, ground),
                 ball(0, 0, -1, real(0.5), GLASS, {}, real(1.5)),
                 ball(-1, 0, -1, real(0.5), GLASS, {}, real(1.5)),
                 ball(1, 0, -1, real(0.5), METAL, {real(0.8), real(0.6), real(0.2)}, 1)};
    } else if (i == cam_from) {
        real R = std::cos(PI / 4);
        world = {ball(-R, 0, -1, R, MATTE, {0, 0, 1}), ball(R, 0, -1, R, MATTE, {1, 0, 0})};
    } else if (st.view == LENS && i == (v4 ? 23 : 21)) {
        cover();
    } else {
        bool bubble = dev && i == glass_from + 1;  // the dev text's air bubble in water
        world = {ball(0, real(-100.5), -1, 100, MATTE, ground),
                 ball(0, 0, cz, real(0.5), MATTE, {real(0.1), real(0.2), real(0.5)}),
                 ball(-1, 0, -1, real(0.5), GLASS, {}, bubble ? real(1.00 / 1.33) : real(1.5)),
                 ball(1, 0, -1, real(0.5), METAL, {real(0.8), real(0.6), real(0.2)}, bubble && !dev_picture ? 1 : 0)};
        // The hollow sphere: a negative radius inside the left one (v3 -0.45 from its Image 18),
        // or in the dev text a sphere of index 1/1.5.
        if (i > glass_from + 1) {
            real r = !v4 && i >= 18 ? real(-0.45) : dev ? real(0.4) : real(-0.4);
            real index = dev ? real(0.67) : real(1.5);
            world.insert(world.begin() + 3, ball(-1, 0, -1, r, GLASS, {}, index));
        }
    }
}

// The camera, as each edition sets it up, and one ray for pixel (i, j).
struct Cam {
    V origin, corner, across, down, u, v;  // v3: lower left corner, horizontal, vertical
    real lens;                             // v3: aperture / 2; v4: focus tan(angle / 2)
};
static Cam cam;
static int W, H;

static void camera(int image, real aspect) {
    V from{0, 0, 0}, at{0, 0, -1}, up{0, 1, 0};
    real vfov = 90, focus = 1;
    cam.lens = 0;
    if (st.view == LOOK_AT || st.view == LENS) {
        from = {-2, 2, 1};
        at = {0, 0, -1};
        if (image == (v4 ? 21 : 19)) vfov = 20;
    }
    if (st.view == LENS) {
        vfov = 20;
        if (image == (v4 ? 23 : 21)) { from = {13, 2, 3}; at = {0, 0, 0}; }
        if (!v4 && image == 20) from = {3, 3, 2};
    }
    V w = unit(from - at), u = unit(cross(up, w)), v = cross(w, u);
    cam.u = u;
    cam.v = v;
    cam.origin = from;
    real h = std::tan(vfov * PI / 180 / 2);
    if (!v4) {
        // v3: the viewport at distance 1 (or focus_dist), 2h high, aspect_ratio 2h wide.
        real vh = st.view >= FOV ? 2 * h : 2, vw = aspect * vh;
        if (st.view == LENS) {
            focus = image == 20 ? len(from - at) : 10;
            cam.lens = (image == 20 ? real(2.0) : real(0.1)) / 2;
        }
        if (st.view <= FOV) {
            cam.across = {vw, 0, 0};
            cam.down = {0, vh, 0};
            cam.corner = from - cam.across / 2 - cam.down / 2 - V{0, 0, 1};
        } else {
            cam.across = focus * vw * u;
            cam.down = focus * vh * v;
            cam.corner = from - cam.across / 2 - cam.down / 2 - focus * w;
        }
        return;
    }
    // v4: the viewport at the focal length (|lookfrom - lookat|, then focus_dist), 2h focal high,
    // as wide as the image's own W/H; pixel (0, 0)'s centre half a pixel in from the upper left.
    if (st.view == LOOK_AT) focus = len(from - at);
    if (st.view == LENS) {
        bool last = image == 23;
        focus = last ? 10 : real(3.4);
        real angle = last ? real(0.6) : 10;
        cam.lens = focus * std::tan(angle / 2 * PI / 180);
    }
    real vh = st.view == FIXED ? 2 : 2 * h * focus, vw = vh * aspect;
    V vu = st.view <= FOV ? V{vw, 0, 0} : vw * u, vv = st.view <= FOV ? V{0, -vh, 0} : vh * -v;
    V wf = st.view <= FOV ? V{0, 0, focus} : focus * w;
    cam.across = vu / real(W);
    cam.down = vv / real(H);
    V upper_left = from - wf - vu / 2 - vv / 2;
    cam.corner = upper_left + real(0.5) * (cam.across + cam.down);
}

static void ray(int i, int j, bool sampled, V &o, V &d) {
    if (!v4) {
        // v3: u = (i + xi)/(W - 1), v = (j + xi)/(H - 1), u drawn first; then the lens.
        real u = sampled ? (i + rnd()) / (W - 1) : real(i) / (W - 1);
        real v = sampled ? (j + rnd()) / (H - 1) : real(j) / (H - 1);
        V off{0, 0, 0};
        if (st.view == LENS) {
            V rd = cam.lens * in_unit_disk();
            off = rd.x * cam.u + rd.y * cam.v;
        }
        o = cam.origin + off;
        d = cam.corner + u * cam.across + v * cam.down - cam.origin - off;
        return;
    }
    // v4: the pixel's centre, moved within its square by (xi - 0.5, xi - 0.5), x drawn first;
    // then the defocus disk if the angle is above 0.
    V p = cam.corner + real(i) * cam.across + real(j) * cam.down;
    if (sampled) {
        real px = -real(0.5) + rnd();
        real py = -real(0.5) + rnd();
        p = p + (px * cam.across + py * cam.down);
    }
    o = cam.origin;
    if (st.view == LENS && cam.lens > 0) {
        V q = in_unit_disk();
        o = cam.origin + q.x * (cam.lens * cam.u) + q.y * (cam.lens * cam.v);
    }
    d = p - o;
}

// Mistakes in writing the file. Levels: int(255.999 c) before antialiasing, then
// int(256 clamp(c, 0, 0.999)), after sqrt from v3's Image 8 / v4's Image 12.
static int level(real c) {
    bool gamma = st.levels == GAMMA;
#if defined(LEARNER_NO_GAMMA)
    gamma = false;
#elif defined(LEARNER_EARLY_GAMMA)
    gamma = true;  // the square root already where the text still writes linear colour
#endif
    if (gamma) c = std::sqrt(c);
#ifdef LEARNER_DOUBLE_GAMMA
    c = std::sqrt(c);
#endif
#ifdef LEARNER_WRAP
    return int(256 * c);  // no clamp: a full channel is written as 256
#else
    if (st.levels == FINE) return int(real(255.999) * c);
    return int(256 * (c < 0 ? 0 : c > real(0.999) ? real(0.999) : c));
#endif
}

int main(int argc, char **argv) {
    if (argc == 3 && !std::strcmp(argv[1], "rand")) {  // as crt_rand N prints the C library's
        crt_srand(1);
        std::printf("%d\n", 2147483647);
        for (long k = std::atol(argv[2]); k > 0; k--) std::printf("%d\n", crt_rand());
        return 0;
    }
    if (argc == 4 && !std::strcmp(argv[3], "layout")) {
        crt_srand(1);
        v4 = !std::strcmp(argv[1], "v4");
        cover();
        for (size_t k = 0; k < world.size(); k++) {
            const Ball &b = world[k];
            std::printf("%zu %.17g %.17g %.17g %.17g ", k, double(b.c.x), double(b.c.y),
                        double(b.c.z), double(b.r));
            const char *kinds[] = {"lambertian", "metal", "dielectric"};
            if (b.kind == GLASS) std::printf("%s %.17g\n", kinds[b.kind], double(b.param));
            else std::printf("%s %.17g %.17g %.17g", kinds[b.kind], double(b.albedo.x),
                             double(b.albedo.y), double(b.albedo.z));
            if (b.kind == METAL) std::printf(" fuzz %.17g\n", double(b.param));
            else if (b.kind == MATTE) std::printf("\n");
        }
        return 0;
    }
    if (argc != 7) {
        std::fprintf(stderr, "usage: editions v3|v4 IMAGE NX NY SAMPLES SEED\n");
        return 2;
    }
    v4 = !std::strcmp(argv[1], "v4");
    int image = std::atoi(argv[2]);
    W = std::atoi(argv[3]);
    H = std::atoi(argv[4]);
    int ns = std::atoi(argv[5]);
    uint32_t seed = uint32_t(std::strtoul(argv[6], nullptr, 10));
    if ((!v4 && std::strcmp(argv[1], "v3")) || !stage(image, st) || W < 2 || H < 2 || ns < 1) {
        std::fprintf(stderr, "no such image: %s %s (or a size below 2)\n", argv[1], argv[2]);
        return 2;
    }
    crt_srand(1);  // the programs never seed: the generator as srand(1) leaves it
    bool last = image == (v4 ? 23 : 21);
    // The aspect the camera sees: v3 the aspect_ratio its listing sets (3:2 for its cover),
    // v4 the image's own W/H.
    real set = !v4 && last ? real(1.5) : real(16.0 / 9.0);
    real own = real(W) / real(H);
#ifdef LEARNER_WRONG_ASPECT
    real aspect = v4 ? set : own;  // v4 fitted to 16:9, v3 to the file's shape
#else
    real aspect = v4 ? own : set;
#endif
    if (st.pic >= NORMALS) scene(image);
    if (seed) crt_srand(seed);
    camera(image, aspect);
    bool sampled = st.levels != FINE;
    if (!sampled) ns = 1;
    std::vector<V> px(size_t(W) * H);
    for (int n = 0; n < H; n++) {
        int j = v4 ? n : H - 1 - n;  // v4 writes j = 0 first (the top), v3 j = H - 1
        for (int i = 0; i < W; i++) {
            V sum{0, 0, 0};
            if (st.pic == GRADIENT) {
                // r = i/(W-1), g = j/(H-1); blue 0.25 in v3, 0 in v4.
                sum = {real(i) / (W - 1), real(j) / (H - 1), v4 ? real(0) : real(0.25)};
            } else {
                for (int s = 0; s < ns; s++) {
                    V o, d;
                    ray(i, j, sampled, o, d);
                    sum = sum + (st.pic < NORMALS ? early(o, d) : color(o, d, st.depth));
                }
            }
            px[size_t(n) * W + i] = sampled ? (real(1) / ns) * sum : sum;
        }
    }
    std::printf("P3\n%d %d\n255\n", W, H);
    for (int n = 0; n < H; n++) {
#ifdef LEARNER_UPSIDE_DOWN
        int row = H - 1 - n;  // rows written bottom first
#else
        int row = n;
#endif
        for (int i = 0; i < W; i++) {
#ifdef LEARNER_MIRRORED
            V c = px[size_t(row) * W + (W - 1 - i)];
#else
            V c = px[size_t(row) * W + i];
#endif
#ifdef LEARNER_CHANNEL_ORDER
            std::printf("%d %d %d\n", level(c.z), level(c.y), level(c.x));  // b g r
#else
            std::printf("%d %d %d\n", level(c.x), level(c.y), level(c.z));
#endif
        }
    }
}
