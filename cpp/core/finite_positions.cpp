#include "openflipper/core/finite_positions.h"

#include <charconv>
#include <cmath>

#include "openflipper/core/errors.h"
#include "openflipper/core/type_registry.h"

namespace of {

namespace {

std::string number_text(double d) {  // shortest round-trip form; "nan", "inf"
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, d);
    return std::string(buf, end);
}

// A branch-free pass the compiler vectorizes: whether any coordinate is not finite.
bool any_nonfinite(const double* x, size_t n) {
    bool bad = false;
    for (size_t i = 0; i < n; ++i) bad |= !std::isfinite(x[i]);
    return bad;
}

}  // namespace

std::string positions_problem(const double* xyz, size_t n, const char* element) {
    if (!xyz || n == 0 || !any_nonfinite(xyz, 3 * n)) return {};
    size_t count = 0, first = 0;
    for (size_t v = 0; v < n; ++v) {
        const double* p = xyz + 3 * v;
        if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) continue;
        if (count++ == 0) first = v;
    }
    const double* p = xyz + 3 * first;
    const std::string plural = std::string(element) == "vertex" ? "vertices" : std::string(element) + "s";
    return std::to_string(count) + " of " + std::to_string(n) + " " + (n == 1 ? std::string(element) : plural) +
           (count == 1 ? " has a non-finite position" : " have non-finite positions") + " (the first: " + element + " " +
           std::to_string(first) + " at (" + number_text(p[0]) + ", " + number_text(p[1]) + ", " + number_text(p[2]) + "))";
}

std::string nonfinite_positions_of(const DataObject& obj) {
    auto& types = TypeRegistry::instance();
    if (!types.has(obj.type_name())) return {};
    const auto arrays = types.get(obj.type_name()).hooks.arrays;
    if (!arrays) return {};
    for (const ArraySlot& s : arrays(const_cast<DataObject&>(obj)))  // only read
        if (s.name == kPositionsArray && s.dtype == DType::Float64 && s.shape.size() == 2 && s.shape[1] == 3)
            return positions_problem(static_cast<const double*>(s.data), size_t(s.shape[0]));
    return {};
}

void require_finite_positions(const DataObject& obj, const std::string& what) {
    const std::string problem = nonfinite_positions_of(obj);
    if (problem.empty()) return;
    throw InvalidInput(what + ": " + obj.type_name() + " " + std::to_string(obj.id()) + " ('" + obj.name() + "'): " + problem +
                       "; positions must be finite: set finite ones (obj.set_points, or write obj.points and call obj.update())");
}

}  // namespace of
