#include "openflipper/plugins/bspline/parameter_selection.h"

#include <algorithm>

#include "openflipper/core/backup.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/bspline_codec.h"
#include "openflipper/types/bspline_objects.h"

namespace of::bspline_ops {

Value select_parameters(FunctionCall& c) {
    DataObject& o = c.get_object("obj");
    const auto* curve = as_bspline_curve(&o);
    const auto* surface = as_bspline_surface(&o);
    if (!curve && !surface)
        throw InvalidInput("bspline.select_parameters: 'obj' must be a BSplineCurve or BSplineSurface, got a " + o.type_name());
    const size_t width = curve ? 1 : 2;
    const NdArray& a = std::get<NdArray>(c.args.at("values"));
    const bool shape_ok = curve ? (a.shape.size() == 1 || (a.shape.size() == 2 && a.shape[1] == 1))
                                : (a.shape.size() == 2 && a.shape[1] == 2);
    if (!shape_ok || a.dtype != DType::Float64)
        throw InvalidInput("bspline.select_parameters: values must be float64 of shape " + std::string(curve ? "(k,)" : "(k, 2)") +
                           ", got " + a.describe());
    auto given = a.values<double>();
    std::vector<double> now = curve ? curve->selection().parameters : surface->selection().parameters;
    const std::string& mode = c.get_string("mode");
    auto find = [&](const double* v) {
        for (size_t i = 0; i + width <= now.size(); i += width)
            if (std::equal(v, v + width, now.begin() + std::ptrdiff_t(i))) return std::ptrdiff_t(i);
        return std::ptrdiff_t(-1);
    };
    for (size_t i = 0; i + width <= given.size(); i += width) {
        const double* v = given.data() + i;
        std::ptrdiff_t at = find(v);
        if (at < 0 && mode != "deselect") now.insert(now.end(), v, v + width);
        else if (at >= 0 && mode != "select") now.erase(now.begin() + at, now.begin() + at + std::ptrdiff_t(width));
    }
    const int64_t rows = int64_t(now.size() / width);
    // Checks the domain (InvalidInput naming the value, nothing changed) and replaces the list, as one undo step
    // of the whole spline (the parameters are no array slot an undo of the selection arrays alone would keep;
    // Topology: the picked points are drawn vertices).
    const NdArray list = curve ? NdArray::copy_of(now.data(), {rows}) : NdArray::copy_of(now.data(), {rows, 2});
    c.scene.backups().apply(o, "bspline.select_parameters", UpdateType::Selection | UpdateType::Topology,
                            [&](DataObject& work) { assign_bspline_array(work, "selection.parameters", list); });
    return int64_t(given.size() / width);
}

}  // namespace of::bspline_ops
