#include "openflipper/core/arrays_part.h"

#include <optional>

#include "openflipper/core/array_slot_hash.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/type_registry.h"

namespace of {

namespace {

// The type's hooks if it has arrays that can be read and assigned.
std::optional<TypeHooks> hooks_for(const DataObject& obj) {
    if (!TypeRegistry::instance().has(obj.type_name())) return std::nullopt;
    TypeHooks h = TypeRegistry::instance().get(obj.type_name()).hooks;
    if (!h.arrays || !h.assign_array) return std::nullopt;
    return h;
}

NdArray copy_of_slot(const ArraySlot& s) {
    const auto* p = static_cast<const std::byte*>(s.data);
    return NdArray::from_bytes(s.dtype, s.shape, std::vector<std::byte>(p, p + (p ? slot_bytes(s) : 0)));
}

}  // namespace

size_t ArraysPart::bytes() const {
    size_t n = sizeof(*this);
    for (auto& [name, a] : arrays) n += name.size() + a.nbytes();
    return n;
}

std::unique_ptr<ArraysPart> save_arrays_part(DataObject& obj, UpdateType update) {
    const std::optional<TypeHooks> hooks = hooks_for(obj);
    if (!hooks || !any(update)) return nullptr;
    auto part = std::make_unique<ArraysPart>();
    for (const ArraySlot& s : hooks->arrays(obj))
        if ((s.update & update) == s.update) part->arrays.emplace_back(s.name, copy_of_slot(s));
    if (part->arrays.empty()) return nullptr;
    return part;
}

bool assign_arrays(DataObject& obj, const DataObject& src, UpdateType update) {
    const std::optional<TypeHooks> hooks = hooks_for(obj);
    if (!hooks || src.type_name() != obj.type_name()) return false;
    auto& source = const_cast<DataObject&>(src);  // the arrays hook hands out writable slots; src is only read
    std::vector<ArraySlot> from, to;
    for (const ArraySlot& s : hooks->arrays(source))
        if ((s.update & update) == s.update) from.push_back(s);
    for (const ArraySlot& s : hooks->arrays(obj))
        if ((s.update & update) == s.update) to.push_back(s);
    if (from.size() != to.size()) return false;
    for (size_t i = 0; i < from.size(); ++i)
        if (from[i].name != to[i].name || from[i].dtype != to[i].dtype || from[i].shape != to[i].shape) return false;
    for (const ArraySlot& s : from) hooks->assign_array(obj, s.name, copy_of_slot(s));
    return true;
}

void swap_arrays_part(DataObject& obj, ArraysPart& part) {
    const std::optional<TypeHooks> hooks = hooks_for(obj);
    if (!hooks) throw InvalidInput("undo: objects of type " + obj.type_name() + " no longer have arrays to restore");
    std::vector<std::pair<std::string, NdArray>> current;
    for (const ArraySlot& s : hooks->arrays(obj))
        for (auto& [name, _] : part.arrays)
            if (s.name == name) current.emplace_back(s.name, copy_of_slot(s));
    if (current.size() != part.arrays.size())
        throw InvalidInput("undo: '" + obj.name() + "' no longer has the arrays this step saved (changed outside undo?)");
    size_t done = 0;
    try {
        for (; done < part.arrays.size(); ++done) hooks->assign_array(obj, part.arrays[done].first, part.arrays[done].second);
    } catch (const std::exception& e) {
        for (size_t i = 0; i < done; ++i)  // put back what was assigned: obj stays as it was
            for (auto& [name, a] : current)
                if (name == part.arrays[i].first) hooks->assign_array(obj, name, a);
        throw InvalidInput("undo: '" + obj.name() + "' cannot take the saved arrays back (changed outside undo?): " + e.what());
    }
    for (auto& [name, a] : current)
        for (auto& [saved_name, saved] : part.arrays)
            if (saved_name == name) saved = std::move(a);
}

}  // namespace of
