// OpenMesh's own reader, for bench_io.py: reads FILE with
// OpenMesh::IO::read_mesh into a default TriMesh REPEAT times and prints
// one JSON line: the fastest wall time and the peak memory it added
// (VmHWM growth).
// Build: c++ -O2 -std=c++17 openmesh_read_bench.cpp -lOpenMeshCore -o openmesh_read_bench
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

// A /proc/self/status field in bytes ("VmRSS:", "VmHWM:").
static long status_bytes(const char* key) {
    FILE* f = std::fopen("/proc/self/status", "r");
    char line[256];
    long kb = 0;
    while (f && std::fgets(line, sizeof line, f))
        if (std::strncmp(line, key, std::strlen(key)) == 0) kb = std::atol(line + std::strlen(key));
    if (f) std::fclose(f);
    return kb * 1024;
}

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s FILE [REPEAT]\n", argv[0]);
        return 2;
    }
    const int repeat = argc > 2 ? std::atoi(argv[2]) : 3;
    // The peak RSS survives fork+exec (it would be the parent's): reset it.
    if (FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
        std::fputs("5", f);
        std::fclose(f);
    }
    const long base = status_bytes("VmRSS:");
    double best = 1e300;
    size_t faces = 0;
    for (int i = 0; i < repeat; ++i) {
        OpenMesh::TriMesh_ArrayKernelT<> mesh;
        OpenMesh::IO::Options opt;
        auto t0 = std::chrono::steady_clock::now();
        if (!OpenMesh::IO::read_mesh(mesh, argv[1], opt)) {
            std::fprintf(stderr, "read_mesh failed: %s\n", argv[1]);
            return 1;
        }
        auto t1 = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
        faces = mesh.n_faces();
    }
    std::printf("{\"seconds\": %.6f, \"peak_bytes\": %ld, \"faces\": %zu}\n", best, status_bytes("VmHWM:") - base, faces);
    return 0;
}
