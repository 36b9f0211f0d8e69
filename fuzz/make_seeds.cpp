// of_make_seeds OUT MAX_BYTES FILE...: builds the fuzzers' seed corpora at
// run time from real files (../shared/data), so no data is copied into the
// repository. Each FILE is copied to OUT/<its extension>/ as it is (malformed
// files too), then, when it loads, written by our writers in every format
// its type has (OBJ, OFF, PLY binary and ASCII, STL binary and ASCII, OM;
// XYZ, PTS and PLY for point clouds, and for a mesh's vertices; the volume
// formats for volume meshes; BVH with
// its first few frames for a motion capture) into OUT/<format>/. Seeds
// larger than MAX_BYTES are left out: small inputs make fast fuzzing.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "openflipper/core/errors.h"
#include "openflipper/plugins/file_bvh/bvh_io.h"
#include "openflipper/plugins/file_obj/obj_io.h"
#include "openflipper/plugins/file_off/off_io.h"
#include "openflipper/plugins/file_om/om_io.h"
#include "openflipper/plugins/file_ply/ply_io.h"
#include "openflipper/plugins/file_stl/stl_io.h"
#include "openflipper/plugins/file_xyz/xyz_io.h"
#include "openflipper/plugins/file_abaqus/abaqus_io.h"
#include "openflipper/plugins/file_gmsh/msh_io.h"
#include "openflipper/plugins/file_hedra/hedra_io.h"
#include "openflipper/plugins/file_medit/medit_io.h"
#include "openflipper/plugins/file_ovm/ovm_io.h"
#include "openflipper/plugins/file_vtk/vtk_io.h"
#include "openflipper/types/volume/volume_mesh.h"
#include "openflipper/types/point_cloud.h"
#include "openflipper/types/skeleton.h"

namespace fs = std::filesystem;
using namespace of;

namespace {

using Reader = std::unique_ptr<DataObject> (*)(const std::string&, const FileOptions&);
using Writer = void (*)(const DataObject&, const std::string&, const FileOptions&);

const std::map<std::string, Reader> kReaders = {{"obj", io::read_obj}, {"off", io::read_off}, {"ply", io::read_ply},
                                                {"stl", io::read_stl}, {"om", io::read_om},   {"xyz", io::read_xyz},
                                                {"pts", io::read_pts},   {"mesh", io::read_medit}, {"msh", io::read_msh},
                                                {"vtk", io::read_vtk},   {"ovm", io::read_ovm},    {"ovmb", io::read_ovmb},
                                                {"hedra", io::read_hedra}, {"inp", io::read_inp},
                                                {"bvh", io::read_bvh}};

struct Output {
    const char* ext;
    Writer write;
    bool binary;
};
const Output kMeshOutputs[] = {{"obj", io::write_obj, true},  {"off", io::write_off, true},  {"ply", io::write_ply, true},
                               {"ply", io::write_ply, false}, {"stl", io::write_stl, true},  {"stl", io::write_stl, false},
                               {"om", io::write_om, true}};
const Output kVolumeOutputs[] = {{"mesh", io::write_medit, true}, {"msh", io::write_msh, true},  {"msh", io::write_msh, false},
                                 {"vtk", io::write_vtk, true},    {"vtk", io::write_vtk, false}, {"ovm", io::write_ovm, true},
                                 {"ovmb", io::write_ovmb, true},  {"hedra", io::write_hedra, true}, {"inp", io::write_inp, true}};
const Output kCloudOutputs[] = {{"ply", io::write_ply, true}, {"ply", io::write_ply, false}, {"xyz", io::write_xyz, true},
                                {"pts", io::write_pts, true}};

// Keeps file in the corpus when it is small enough; true when kept.
bool keep(const fs::path& file, uintmax_t max_bytes) {
    if (fs::file_size(file) <= max_bytes) return true;
    fs::remove(file);
    return false;
}

// The capture's hierarchy with its first frames only, as BVH.
bool keep_short_capture(const SkeletonObject& s, const fs::path& file, uintmax_t max_bytes) {
    auto copy = s.clone();
    auto& shortened = *as_skeleton(copy.get());
    for (const auto& [name, a] : s.animations()) {
        const size_t n = std::min<size_t>(a.n_frames(s.n_channels()), 4) * s.n_channels();
        shortened.set_animation(name, Animation(a.frame_time, {a.values().begin(), a.values().begin() + std::ptrdiff_t(n)}));
    }
    io::write_bvh(shortened, file.string());
    return keep(file, max_bytes);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s OUT MAX_BYTES FILE...\n", argv[0]);
        return 2;
    }
    const fs::path out = argv[1];
    const uintmax_t max_bytes = std::stoull(argv[2]);
    int seeds = 0;
    for (int i = 3; i < argc; ++i) {
        const fs::path in = argv[i];
        const std::string ext = in.extension().string().substr(in.extension().empty() ? 0 : 1);
        const auto reader = kReaders.find(ext);
        if (reader == kReaders.end()) continue;
        const std::string stem = in.stem().string();
        fs::create_directories(out / ext);
        const fs::path raw = out / ext / in.filename();
        fs::copy_file(in, raw, fs::copy_options::overwrite_existing);
        seeds += keep(raw, max_bytes);
        std::unique_ptr<DataObject> obj;
        try {
            obj = reader->second(in.string(), {});
        } catch (const FileFormatError&) {
            continue;  // a malformed seed: kept as it is
        }
        if (const auto* skel = as_skeleton(obj.get())) {
            seeds += keep_short_capture(*skel, out / ext / (stem + "_short." + ext), max_bytes);
            continue;
        }
        const bool cloud = as_point_cloud(obj.get()) != nullptr;
        if (as_volume_mesh(obj.get())) {  // volume meshes: every volume format that holds their cells
            for (const Output& o : kVolumeOutputs) {
                FileOptions opts;
                opts.binary = o.binary;
                fs::create_directories(out / o.ext);
                const fs::path file = out / o.ext / (stem + "_from_" + ext + (o.binary ? "" : "_ascii") + "." + o.ext);
                try {
                    o.write(*obj, file.string(), opts);
                } catch (const InvalidInput&) {
                    continue;  // polyhedra in an element format
                }
                seeds += keep(file, max_bytes);
            }
            continue;
        }
        std::vector<std::pair<const DataObject*, Output>> outputs;
        for (const Output& o : cloud ? std::span<const Output>(kCloudOutputs) : std::span<const Output>(kMeshOutputs))
            outputs.push_back({obj.get(), o});
        // A mesh's vertices as a point cloud too: seeds for XYZ, PTS and point-cloud PLY.
        FileOptions as_points;
        as_points.prefer_type = "PointCloud";
        // (Readers whose format holds no point clouds, such as a surface read
        // from a volume format, give their usual type: no cloud seeds then.)
        const auto points = cloud ? nullptr : reader->second(in.string(), as_points);
        if (as_point_cloud(points.get()))
            for (const Output& o : kCloudOutputs) outputs.push_back({points.get(), o});
        for (const auto& output : outputs) {
            const DataObject* source = output.first;
            const Output& o = output.second;
            FileOptions opts;
            opts.binary = o.binary;
            fs::create_directories(out / o.ext);
            const std::string kind = source == points.get() ? "_points" : "";
            const fs::path file = out / o.ext / (stem + "_from_" + ext + kind + (o.binary ? "" : "_ascii") + "." + o.ext);
            try {
                o.write(*source, file.string(), opts);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "%s: %s\n", file.c_str(), e.what());
                return 1;
            }
            seeds += keep(file, max_bytes);
        }
    }
    std::printf("%d seeds in %s\n", seeds, out.c_str());
    return 0;
}
