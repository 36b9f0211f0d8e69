// openflipper._core: the C++ core as a Python extension. Classes are
// declared before they are used in signatures (core, then types).
#include "openflipper/bindings/bindings.h"

PYBIND11_MODULE(_core, m) {
    using namespace of::py_bind;
    m.doc() = "openflipper's C++ core (use the openflipper package, not this module)";
    bind_core(m);
    bind_recorder(m);
    bind_plugins(m);
    bind_types(m);
    bind_point_cloud(m);
    bind_volume(m);
    bind_bspline(m);
    bind_primitives(m);
    bind_skeleton(m);
    bind_jobs(m);
    bind_input_device(m);
#ifdef OF_HAVE_scenegraph
    bind_scenegraph(m);
#endif
    bind_input(m);  // after the scene graph: Navigator takes a Camera
#ifdef OF_HAVE_render
    bind_render(m);
#endif
#ifdef OF_HAVE_selection
    bind_selection(m);
#endif
    bind_type_hooks(m);
}
