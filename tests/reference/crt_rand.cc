// Prints the C library's rand() stream of a program that never seeds it, one value a line:
// the generator the later editions' programs draw every number from. Usage: crt_rand N
#include <cstdio>
#include <cstdlib>

int main(int argc, char **argv) {
    long n = argc > 1 ? std::atol(argv[1]) : 20;
    std::printf("%d\n", RAND_MAX);
    for (long i = 0; i < n; i++) std::printf("%d\n", std::rand());
    return 0;
}
