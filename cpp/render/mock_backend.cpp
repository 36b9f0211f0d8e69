#include "openflipper/render/mock_backend.h"

namespace of {

ProgramHandle MockBackend::create_program(const std::string& vs, const std::string& fs) {
    ++stats_.programs_compiled;
    sources.push_back(vs);
    sources.push_back(fs);
    return {++next_};
}

void MockBackend::use_program(ProgramHandle p) {
    if (p.id != program_.id) ++stats_.program_binds;
    program_ = p;
}

void MockBackend::apply_state(const RenderState& s) {
    if (!have_state_ || !(s == current_)) ++stats_.state_changes;
    have_state_ = true;
    current_ = s;
}

void MockBackend::draw(const RenderObject& ro) {
    ++stats_.draw_calls;
    draw_log.push_back(ro.debug_name);
}

StateSnapshot MockBackend::query_state() {
    const RenderState& s = current_;
    return {{double(s.depth_test), double(s.depth_write), double(s.depth_func), double(s.blend), double(s.cull_back),
             double(s.polygon_offset), s.offset_factor, s.offset_units, s.line_width, s.point_size, double(s.color_write),
             double(program_.id)},
            {"depth_test", "depth_write", "depth_func", "blend", "cull", "polygon_offset", "offset_factor", "offset_units",
             "line_width", "point_size", "color_write", "program"}};
}

std::string StateSnapshot::diff(const StateSnapshot& o) const {
    std::string d;
    for (size_t i = 0; i < values.size() && i < o.values.size(); ++i)
        if (values[i] != o.values[i])
            d += (i < names.size() ? names[i] : std::to_string(i)) + ": " + std::to_string(values[i]) + " != " + std::to_string(o.values[i]) + "; ";
    return d;
}

}  // namespace of
