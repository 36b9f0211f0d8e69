// Bindings of jobs, progress and undo/redo (filled in by the algorithms work).
#include "openflipper/bindings/bindings.h"

namespace of::py_bind {

void bind_jobs(py::module_&) {}

}  // namespace of::py_bind
