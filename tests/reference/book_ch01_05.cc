// An independent check of chapters 1-5: the book's arithmetic in 32-bit floats, written from the
// formulas in shared/book-scenes.md. Usage: book_ch01_05 CHAPTER [single] [NX NY] > image.ppm
// (200 x 100 unless NX NY are given). For the check tool's tests, a learner's mistakes in
// writing the file are compile-time switches (LEARNER_* below), each changing one thing.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

struct V { float x, y, z; };
static V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
static V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
static V operator*(float t, V a) { return {t * a.x, t * a.y, t * a.z}; }
static float dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static V unit(V a) { float l = std::sqrt(dot(a, a)); return {a.x / l, a.y / l, a.z / l}; }

static V sky(V d) {
    float t = 0.5f * (unit(d).y + 1.0f);
    return (1.0f - t) * V{1, 1, 1} + t * V{0.5f, 0.7f, 1.0f};
}

// Nearest root of |o + t d - c|^2 = r^2 within (tmin, tmax), or -1.
static float nearest(V o, V d, V c, float r, float tmin, float tmax) {
    V oc = o - c;
    float a = dot(d, d), b = dot(oc, d), cc = dot(oc, oc) - r * r;
    float disc = b * b - a * cc;
    if (disc <= 0) return -1;
    float t = (-b - std::sqrt(disc)) / a;
    if (t > tmin && t < tmax) return t;
    t = (-b + std::sqrt(disc)) / a;
    if (t > tmin && t < tmax) return t;
    return -1;
}

int main(int argc, char **argv) {
    int ch = argc > 1 ? std::atoi(argv[1]) : 1;
    bool single = argc > 2 && std::strcmp(argv[2], "single") == 0;
    int nx = 200, ny = 100;
    if (argc >= 4 && std::atoi(argv[argc - 2]) > 0) {
        nx = std::atoi(argv[argc - 2]);
        ny = std::atoi(argv[argc - 1]);
    }
    std::printf("P3\n%d %d\n255\n", nx, ny);
    V llc{-2, -1, -1}, hor{4, 0, 0}, ver{0, 2, 0}, org{0, 0, 0};
#ifdef LEARNER_UPSIDE_DOWN
    for (int j = 0; j < ny; j++) {
#else
    for (int j = ny - 1; j >= 0; j--) {
#endif
#ifdef LEARNER_MIRRORED
        for (int i = nx - 1; i >= 0; i--) {
#else
        for (int i = 0; i < nx; i++) {
#endif
            float u = float(i) / float(nx), v = float(j) / float(ny);
            V col{u, v, 0.2f};
            if (ch >= 3) {
                V d = llc + u * hor + v * ver;
                col = sky(d);
                if (ch == 4) {
                    V oc = org - V{0, 0, -1};
                    float a = dot(d, d), b = 2.0f * dot(oc, d), c = dot(oc, oc) - 0.25f;
                    if (b * b - 4 * a * c > 0) col = V{1, 0, 0};
                } else if (ch == 5 && single) {
                    V oc = org - V{0, 0, -1};
                    float a = dot(d, d), b = 2.0f * dot(oc, d), c = dot(oc, oc) - 0.25f;
                    float disc = b * b - 4 * a * c;
                    float t = disc < 0 ? -1.0f : (-b - std::sqrt(disc)) / (2.0f * a);
                    if (t > 0) {
                        V n = unit(org + t * d - V{0, 0, -1});
                        col = 0.5f * (n + V{1, 1, 1});
                    }
                } else if (ch == 5) {
                    V cs[2] = {{0, 0, -1}, {0, -100.5f, -1}};
                    float rs[2] = {0.5f, 100};
                    float best = 1e30f;
                    int hit = -1;
                    for (int k = 0; k < 2; k++) {
                        float t = nearest(org, d, cs[k], rs[k], 0, best);
                        if (t > 0) { best = t; hit = k; }
                    }
                    if (hit >= 0) {
                        V p = org + best * d;
                        V n = (1.0f / rs[hit]) * (p - cs[hit]);
                        col = 0.5f * (n + V{1, 1, 1});
                    }
                }
            }
#ifdef LEARNER_EARLY_GAMMA
            col = V{std::sqrt(col.x), std::sqrt(col.y), std::sqrt(col.z)};
#endif
#ifdef LEARNER_BGR
            col = V{col.z, col.y, col.x};
#endif
            std::printf("%d %d %d\n", int(255.99f * col.x), int(255.99f * col.y),
                        int(255.99f * col.z));
        }
    }
}
