// Writes the tests' VRM 1.0 avatar (vrm1_avatar.h) for the export fixture (export_files.sh).
// usage: write-vrm1-avatar OUT.vrm
#include <cstdio>
#include <exception>

#include "atomic_file.h"
#include "vrm1_avatar.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: write-vrm1-avatar OUT.vrm\n");
        return 2;
    }
    try {
        fa::writeFileAtomically(argv[1], fa::testing_support::joinGlb(fa::testing_support::vrm1Avatar()));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "write-vrm1-avatar: %s\n", e.what());
        return 1;
    }
    return 0;
}
