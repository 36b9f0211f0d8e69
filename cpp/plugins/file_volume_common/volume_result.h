#pragma once
// The last step of every element-format reader (Medit, Gmsh, VTK,
// Abaqus): the points, cells, surface elements and properties it parsed
// become a TetrahedralMesh / HexahedralMesh / VolumeMesh (mixed cells),
// or, for a file with no volume cells at all, a surface mesh of its
// surface elements. Problems the data survives are logged as warnings
// under the plug-in's name; what it does not survive (a cell using a
// missing vertex) is a FileFormatError naming the file.
#include <memory>
#include <string>
#include <vector>

#include "openflipper/core/file_format_registry.h"
#include "openflipper/types/volume/volume_mesh.h"

namespace of::io {

// Cells of one type, in file order.
struct CellBlock {
    volume::CellType type;
    volume::IndexArray vertices;  // n * the type's vertex count
};

struct VolumeData {
    PointArray points;
    std::vector<CellBlock> blocks;   // cell properties follow the blocks' order
    SurfaceElements surface;
    volume::PropertyStore properties;  // Vertex, Cell, SurfaceElement and Mesh entities
    std::vector<VolumeGroupName> groups;
    std::vector<std::string> warnings;  // joined into one logged message

    size_t n_vertices() const { return points.size() / 3; }
    size_t n_cells() const;
    // The block of `type` cells at the end (appended when the last block is of another type).
    CellBlock& block(volume::CellType type);
};

// Indices must be < n_vertices (the readers check them where they can name
// the line); throws FileFormatError for a file without cells or faces.
std::unique_ptr<DataObject> make_volume_object(VolumeData&& data, const std::string& path, const std::string& plugin);

// Logs d.warnings (if any) as one warning "path: w1; w2".
void log_warnings(const std::vector<std::string>& warnings, const std::string& path, const std::string& plugin);

}  // namespace of::io
