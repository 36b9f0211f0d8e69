// openflipper-app: the desktop app's executable. It embeds the Python
// interpreter (pybind11), imports the installed openflipper package and
// runs openflipper.app.main(): the window, the scene and the console live
// in that one interpreter, with the environment's site-packages.
#include <pybind11/embed.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

fs::path own_path() {
    std::error_code ec;
    fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : p;
}

// The program name Python derives sys.prefix from. Installed by `pip install .`
// the launcher sits in the venv's bin/, beside pyvenv.cfg's folder, and is its
// own program (Python then finds the venv as for bin/python). A build-tree
// launcher uses the interpreter CMake was configured with.
std::string program_name(const fs::path& exe) {
    std::error_code ec;
    if (!exe.empty()) {
        fs::path dir = exe.parent_path();
        if (fs::exists(dir / "pyvenv.cfg", ec) || fs::exists(dir.parent_path() / "pyvenv.cfg", ec)) return exe.string();
        if (fs::exists(dir / "python3", ec)) return (dir / "python3").string();  // a system or conda prefix
    }
    return OF_CONFIGURED_PYTHON;
}

// The interpreter scripts in the app should start as sys.executable (subprocesses,
// multiprocessing): the environment's python beside the launcher, else the configured one.
std::string python_executable(const fs::path& exe) {
    std::error_code ec;
    for (const char* name : {"python3", "python"})
        if (!exe.empty() && fs::exists(exe.parent_path() / name, ec)) return (exe.parent_path() / name).string();
    return OF_CONFIGURED_PYTHON;
}

}  // namespace

int main(int argc, char** argv) {
    fs::path exe = own_path();
    PyConfig config;
    PyConfig_InitPythonConfig(&config);
    config.parse_argv = 0;  // sys.argv is ours, options are the app's
    std::string name = program_name(exe);
    PyStatus st = PyConfig_SetBytesString(&config, &config.program_name, name.c_str());
    if (PyStatus_Exception(st)) {
        std::fprintf(stderr, "openflipper-app: cannot set the Python program name %s\n", name.c_str());
        return 1;
    }
    try {
        py::scoped_interpreter python(&config, argc, argv, false);
        int code = 1;
        try {
            // A development build (build-X/bin) prefers build-X/pydev (scripts/dev_link.sh) unless PYTHONPATH says otherwise.
            fs::path dev = exe.parent_path().parent_path() / "pydev";
            std::error_code ec;
            if (!std::getenv("PYTHONPATH") && fs::exists(dev / "openflipper", ec))
                py::module_::import("sys").attr("path").attr("insert")(0, dev.string());
            py::module_::import("sys").attr("executable") = python_executable(exe);
            py::object result = py::module_::import("openflipper.app").attr("main")();
            code = result.is_none() ? 0 : result.cast<int>();
        } catch (py::error_already_set& e) {
            if (e.matches(PyExc_SystemExit)) {
                py::object c = e.value().attr("code");
                code = c.is_none() ? 0 : py::isinstance<py::int_>(c) ? c.cast<int>() : 1;
                if (!c.is_none() && !py::isinstance<py::int_>(c)) std::fprintf(stderr, "%s\n", py::str(c).cast<std::string>().c_str());
            } else {
                if (e.matches(PyExc_ImportError))
                    std::fprintf(stderr, "openflipper-app: cannot import the openflipper package with %s (sys.prefix %s); "
                                         "install it into that environment (pip install .) or set PYTHONPATH\n",
                                 name.c_str(), py::str(py::module_::import("sys").attr("prefix")).cast<std::string>().c_str());
                e.restore();
                PyErr_Print();
                code = 1;
            }
        }
        return code;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "openflipper-app: cannot start Python (%s): %s\n", name.c_str(), e.what());
        return 1;
    }
}
