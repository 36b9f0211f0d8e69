#include "openflipper/types/point_cloud_encoding.h"

#include <algorithm>
#include <cstring>
#include <optional>

#include "openflipper/core/errors.h"
#include "openflipper/types/point_cloud.h"

namespace of {

namespace {

const char* const kNames[] = {"points", "normals", "colors", "radii", "selection.vertices"};

std::optional<ArraySlot> slot_of(PointCloudObject& pc, const std::string& name) {
    const auto n = int64_t(pc.size());
    if (name == "points") return ArraySlot{name, pc.positions().data(), DType::Float64, {n, 3}, UpdateType::Geometry};
    if (name == "normals" && pc.has_normals()) return ArraySlot{name, pc.normals().data(), DType::Float64, {n, 3}, UpdateType::Normals};
    if (name == "colors" && pc.has_colors()) return ArraySlot{name, pc.colors().data(), DType::Float32, {n, 4}, UpdateType::Color};
    if (name == "radii" && pc.has_radii()) return ArraySlot{name, pc.radii().data(), DType::Float32, {n}, UpdateType::Geometry};
    if (name == "selection.vertices") {
        pc.selection().resize(pc.size());
        return ArraySlot{name, pc.selection().data(), DType::Bool, {n}, UpdateType::Selection};
    }
    return std::nullopt;
}

size_t bytes_of(const ArraySlot& s) {
    size_t n = dtype_size(s.dtype);
    for (int64_t d : s.shape) n *= size_t(d);
    return n;
}

void assign(PointCloudObject& pc, const std::string& name, const NdArray& a) {
    const auto n = int64_t(pc.size());
    std::optional<ArraySlot> want;  // the shape it must have (normals, colors and radii may not exist yet)
    if (name == "normals") want = ArraySlot{name, nullptr, DType::Float64, {n, 3}, UpdateType::Normals};
    else if (name == "colors") want = ArraySlot{name, nullptr, DType::Float32, {n, 4}, UpdateType::Color};
    else if (name == "radii") want = ArraySlot{name, nullptr, DType::Float32, {n}, UpdateType::Geometry};
    else want = slot_of(pc, name);
    if (!want) throw InvalidInput("PointCloud has no array '" + name + "' (arrays: points, normals, colors, radii, selection.vertices)");
    if (a.dtype != want->dtype || a.shape != want->shape) {
        std::string shape;
        for (size_t i = 0; i < want->shape.size(); ++i) shape += (i ? ", " : "") + std::to_string(want->shape[i]);
        throw InvalidInput(name + " must be " + dtype_name(want->dtype) + " (" + shape + (want->shape.size() == 1 ? ",)" : ")") +
                           ", got " + a.describe());
    }
    if (a.dtype == DType::Bool)
        for (size_t i = 0; i < a.nbytes(); ++i)
            if (unsigned(a.data()[i]) > 1) throw InvalidInput(name + ": a bool mask holds a byte other than 0 and 1");
    if (name == "normals") pc.normals().resize(size_t(n) * 3);
    if (name == "colors") pc.colors().resize(size_t(n) * 4);
    if (name == "radii") pc.radii().resize(size_t(n));
    auto s = slot_of(pc, name);
    if (a.nbytes()) std::memcpy(s->data, a.data(), a.nbytes());
}

EncodedObject encode(const DataObject& obj) {
    auto& pc = const_cast<PointCloudObject&>(dynamic_cast<const PointCloudObject&>(obj));  // slot_of sizes the mask; no data changes
    EncodedObject e;
    e.type = pc.type_name();
    for (const char* name : kNames) {
        auto s = slot_of(pc, name);
        if (!s) continue;
        const auto* bytes = static_cast<const std::byte*>(s->data);
        const size_t nb = bytes_of(*s);
        if (s->dtype == DType::Bool && std::all_of(bytes, bytes + nb, [](std::byte b) { return b == std::byte{0}; })) continue;
        e.arrays[name] = NdArray::from_bytes(s->dtype, s->shape, std::vector<std::byte>(bytes, bytes + nb));
    }
    return e;
}

std::unique_ptr<DataObject> decode(const EncodedObject& e) {
    auto it = e.arrays.find("points");
    if (it == e.arrays.end()) throw InvalidInput("PointCloud: the encoded cloud has no 'points'");
    const NdArray& p = it->second;
    if (p.dtype != DType::Float64 || p.shape.size() != 2 || p.shape[1] != 3)
        throw InvalidInput("PointCloud: points must be float64 (n, 3), got " + p.describe());
    auto pc = std::make_unique<PointCloudObject>();
    pc->positions().assign(p.values<double>().begin(), p.values<double>().end());
    pc->selection().assign(pc->size(), 0);
    for (auto& [name, a] : e.arrays)
        if (name != "points") assign(*pc, name, a);
    return pc;
}

std::vector<ArraySlot> view_slots(DataObject& obj) {
    auto& pc = dynamic_cast<PointCloudObject&>(obj);
    std::vector<ArraySlot> out;
    for (const char* name : kNames)
        if (auto s = slot_of(pc, name)) out.push_back(*s);
    return out;
}

}  // namespace

void set_point_cloud_recording_hooks(TypeHooks& hooks) {
    hooks.encode = encode;
    hooks.decode = decode;
    hooks.arrays = view_slots;
    hooks.assign_array = [](DataObject& obj, const std::string& name, const NdArray& a) {
        assign(dynamic_cast<PointCloudObject&>(obj), name, a);
    };
}

}  // namespace of
