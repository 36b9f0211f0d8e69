#pragma once
// FrameStats as the Python dict both View.stats() and the app's viewports return.
#include <pybind11/pybind11.h>

#include "openflipper/render/renderer.h"

namespace of::py_bind {

inline pybind11::dict frame_stats_dict(const FrameStats& s) {
    pybind11::dict d;
    d["objects"] = s.objects;
    d["draw_calls"] = s.draw_calls;
    d["program_switches"] = s.program_switches;
    d["state_changes"] = s.state_changes;
    d["passes"] = s.passes;
    d["collect_ms"] = s.collect_ms;
    d["sort_ms"] = s.sort_ms;
    d["submit_ms"] = s.submit_ms;
    return d;
}

}  // namespace of::py_bind
