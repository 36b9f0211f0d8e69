// Bindings of the plug-in manager: C++ plug-ins load here; Python plug-ins
// record themselves so every front end sees one list.
#include "openflipper/bindings/bindings.h"
#include "openflipper/core/plugin_interfaces.h"
#include "openflipper/core/plugin_manager.h"

namespace of::py_bind {

static py::dict record_to_dict(const PluginRecord& r) {
    py::dict d;
    d["name"] = r.info.name;
    d["description"] = r.info.description;
    d["version"] = r.info.version;
    d["interfaces"] = r.info.interfaces;
    d["batch_ok"] = r.info.batch_ok;
    d["path"] = r.path;
    d["language"] = r.language;
    d["status"] = plugin_status_name(r.status);
    d["reason"] = r.reason;
    d["problems"] = r.problems;
    return d;
}

void bind_plugins(py::module_& m) {
    m.def("load_plugin_directory",
          [](const std::string& dir, bool batch) {
              py::gil_scoped_release nogil;
              return PluginManager::instance().load_directory(dir, batch);
          },
          py::arg("dir"), py::arg("batch_mode") = true, "Loads every of_plugin_*.so in dir; returns how many loaded.");
    m.def("load_plugin_library",
          [](const std::string& path, bool batch) {
              py::gil_scoped_release nogil;
              return PluginManager::instance().load_library(path, batch);
          },
          py::arg("path"), py::arg("batch_mode") = true);
    m.def("unload_plugin", [](const std::string& name) { PluginManager::instance().unload(name); });
    m.def("plugin_records",
          [] {
              py::list out;
              for (auto& r : PluginManager::instance().records()) out.append(record_to_dict(r));
              return out;
          },
          "Every plug-in seen, C++ and Python, with status ('loaded', 'failed', 'skipped') and reason.");
    m.def("record_plugin",
          [](py::dict d) {
              PluginRecord r;
              r.info.name = d["name"].cast<std::string>();
              r.info.description = d.contains("description") ? d["description"].cast<std::string>() : "";
              r.info.version = d.contains("version") ? d["version"].cast<std::string>() : "1.0";
              r.info.interfaces = d.contains("interfaces") ? d["interfaces"].cast<std::vector<std::string>>() : std::vector<std::string>{};
              r.info.batch_ok = d.contains("batch_ok") ? d["batch_ok"].cast<bool>() : true;
              r.path = d.contains("path") ? d["path"].cast<std::string>() : "";
              r.language = "Python";
              std::string status = d.contains("status") ? d["status"].cast<std::string>() : "loaded";
              r.status = status == "loaded" ? PluginStatus::Loaded : status == "skipped" ? PluginStatus::Skipped : PluginStatus::Failed;
              r.reason = d.contains("reason") ? d["reason"].cast<std::string>() : "";
              if (d.contains("problems")) r.problems = d["problems"].cast<std::vector<std::string>>();
              PluginManager::instance().record(r);
          },
          "Records a Python plug-in's load status.");
    m.def("_record_registrations",
          [](py::function fn) {
              RegistrationRecorder rec;
              fn();
              py::dict out;
              for (auto& [kind, names] : rec.registrations()) out[py::str(kind)] = names;
              return out;
          },
          py::arg("fn"), "Calls fn() and returns what it registered: {kind: [names]} (function, file format, renderer...).");
    m.def("interface_problems", &interface_problems, py::arg("interfaces"), py::arg("registrations"),
          "What disagrees between declared interfaces and registrations ({kind: [names]}), one sentence each.");
    m.def("known_interfaces", &known_interfaces, "The interface names a plug-in may declare.");
    m.def("forget_plugin", [](const std::string& name) { PluginManager::instance().forget(name); });
    m.def("plugin_loaded", [](const std::string& name) { return PluginManager::instance().is_loaded(name); });
}

}  // namespace of::py_bind
