#include "py_callback.h"

#include "python_env.h"

namespace ofapp {

bool PyCallback::call() const {
    return with_python(what_.toStdString(), [this] { fn_(); });
}

bool PyCallback::call(const std::function<py::object()>& value) const {
    return with_python(what_.toStdString(), [&] { fn_(value()); });
}

}  // namespace ofapp
