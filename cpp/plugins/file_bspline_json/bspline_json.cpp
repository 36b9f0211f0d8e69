#include "openflipper/plugins/file_bspline_json/bspline_json.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <fstream>
#include <sstream>

#include "openflipper/core/errors.h"
#include "openflipper/core/file_system_error.h"
#include "openflipper/core/loaded_group.h"
#include "openflipper/types/bspline_objects.h"

namespace of::io {

namespace {

using nlohmann::json;
constexpr const char* kFormat = "openflipper.bspline";

// Reads one file's JSON, turning every problem into a FileFormatError at a JSON path.
struct Reader {
    const std::string& path;

    [[noreturn]] void fail(const std::string& where, const std::string& what) const { throw FileFormatError(path, where, what); }

    const json& at(const json& j, const std::string& where, const char* key) const {
        if (!j.is_object()) fail(where, "expected an object");
        auto it = j.find(key);
        if (it == j.end()) fail(where, std::string("the key \"") + key + "\" is missing");
        return *it;
    }
    bool has(const json& j, const char* key) const { return j.is_object() && j.contains(key); }

    double number(const json& j, const std::string& where) const {
        if (!j.is_number()) fail(where, "expected a number, got " + std::string(j.type_name()));
        return j.get<double>();
    }
    int integer(const json& j, const std::string& where) const {
        if (!j.is_number_integer()) fail(where, "expected an integer, got " + (j.is_number() ? j.dump() : std::string(j.type_name())));
        auto v = j.get<int64_t>();
        if (v < -1000000 || v > 1000000) fail(where, "the integer " + std::to_string(v) + " is out of range");
        return int(v);
    }
    std::vector<double> numbers(const json& j, const std::string& where) const {
        if (!j.is_array()) fail(where, "expected an array of numbers, got " + std::string(j.type_name()));
        std::vector<double> out;
        out.reserve(j.size());
        for (size_t i = 0; i < j.size(); ++i) out.push_back(number(j[i], where + "/" + std::to_string(i)));
        return out;
    }
    // Points of 2 (z = 0) or 3 coordinates, appended to out.
    void point(const json& j, const std::string& where, std::vector<double>& out) const {
        auto p = numbers(j, where);
        if (p.size() != 2 && p.size() != 3) fail(where, "a point needs 2 or 3 coordinates, got " + std::to_string(p.size()));
        out.insert(out.end(), p.begin(), p.end());
        if (p.size() == 2) out.push_back(0.0);
    }
    std::vector<double> points(const json& j, const std::string& where) const {
        if (!j.is_array()) fail(where, "expected an array of points");
        std::vector<double> out;
        for (size_t i = 0; i < j.size(); ++i) point(j[i], where + "/" + std::to_string(i), out);
        return out;
    }
    // A net of rows of points: (n_u, n_v) and the points.
    std::vector<double> net(const json& j, const std::string& where, size_t& n_u, size_t& n_v) const {
        if (!j.is_array() || j.empty()) fail(where, "expected a non-empty array of rows of points");
        std::vector<double> out;
        n_u = j.size();
        n_v = 0;
        for (size_t i = 0; i < j.size(); ++i) {
            std::string w = where + "/" + std::to_string(i);
            if (!j[i].is_array()) fail(w, "expected a row of points");
            if (i == 0) n_v = j[i].size();
            else if (j[i].size() != n_v) fail(w, "rows differ in length (" + std::to_string(j[i].size()) + " vs " + std::to_string(n_v) + ")");
            for (size_t k = 0; k < j[i].size(); ++k) point(j[i][k], w + "/" + std::to_string(k), out);
        }
        return out;
    }

    // Builds the object, reporting the spline's own checks at `where`.
    template <class Obj, class Geometry>
    std::unique_ptr<DataObject> make(Geometry g, const std::string& where, const std::string& name) const {
        try {
            auto obj = std::make_unique<Obj>(std::move(g));
            if (!name.empty()) obj->set_name(name);
            return obj;
        } catch (const InvalidInput& e) {
            fail(where, e.what());
        }
    }
    std::string name_of(const json& j, const char* key) const { return has(j, key) && j[key].is_string() ? j[key].get<std::string>() : ""; }

    std::unique_ptr<DataObject> native(const json& j, const std::string& where) const {
        const json& type = at(j, where, "type");
        std::string t = type.is_string() ? type.get<std::string>() : "";
        std::string name = name_of(j, "name");
        if (t == "BSplineCurve") {
            BSplineCurve c;
            c.degree = integer(at(j, where, "degree"), where + "/degree");
            c.knots = numbers(at(j, where, "knots"), where + "/knots");
            c.points = points(at(j, where, "control_points"), where + "/control_points");
            if (has(j, "weights")) c.weights = numbers(j["weights"], where + "/weights");
            return make<BSplineCurveObject>(std::move(c), where, name);
        }
        if (t == "BSplineSurface") {
            BSplineSurface s;
            s.degree_u = integer(at(j, where, "degree_u"), where + "/degree_u");
            s.degree_v = integer(at(j, where, "degree_v"), where + "/degree_v");
            s.knots_u = numbers(at(j, where, "knots_u"), where + "/knots_u");
            s.knots_v = numbers(at(j, where, "knots_v"), where + "/knots_v");
            s.points = net(at(j, where, "control_points"), where + "/control_points", s.n_u, s.n_v);
            if (has(j, "weights")) {
                const json& w = j["weights"];
                if (!w.is_array() || w.size() != s.n_u) fail(where + "/weights", "expected " + std::to_string(s.n_u) + " rows of weights");
                for (size_t i = 0; i < w.size(); ++i) {
                    auto row = numbers(w[i], where + "/weights/" + std::to_string(i));
                    if (row.size() != s.n_v) fail(where + "/weights/" + std::to_string(i), "expected " + std::to_string(s.n_v) + " weights");
                    s.weights.insert(s.weights.end(), row.begin(), row.end());
                }
            }
            return make<BSplineSurfaceObject>(std::move(s), where, name);
        }
        fail(where + "/type", "expected \"BSplineCurve\" or \"BSplineSurface\", got " + type.dump());
    }

    std::unique_ptr<DataObject> sibl(const json& j) const {
        const json& cls = at(j, "", "class");
        std::string name = name_of(j, "name");
        if (cls == "curve") {
            BSplineCurve c;
            c.degree = integer(at(j, "", "degree_t"), "/degree_t");
            c.knots = numbers(at(j, "", "knot_vector_t"), "/knot_vector_t");
            c.points = points(at(j, "", "coefficients"), "/coefficients");
            return make<BSplineCurveObject>(std::move(c), "", name);
        }
        if (cls == "surface") {
            BSplineSurface s;
            s.degree_u = integer(at(j, "", "degree_t"), "/degree_t");
            s.degree_v = integer(at(j, "", "degree_u"), "/degree_u");
            s.knots_u = numbers(at(j, "", "knot_vector_t"), "/knot_vector_t");
            s.knots_v = numbers(at(j, "", "knot_vector_u"), "/knot_vector_u");
            s.points = net(at(j, "", "coefficients"), "/coefficients", s.n_u, s.n_v);
            return make<BSplineSurfaceObject>(std::move(s), "", name);
        }
        fail("/class", "expected \"curve\" or \"surface\", got " + cls.dump());
    }

    std::unique_ptr<DataObject> geomdl_shape(const json& d, const std::string& type, const std::string& where) const {
        const json& cp = at(d, where, "control_points");
        std::vector<double> pts = points(at(cp, where + "/control_points", "points"), where + "/control_points/points");
        std::vector<double> w;
        if (has(cp, "weights")) w = numbers(cp["weights"], where + "/control_points/weights");
        std::string name = name_of(d, "name");
        if (type == "curve") {
            BSplineCurve c;
            c.degree = integer(at(d, where, "degree"), where + "/degree");
            c.knots = numbers(at(d, where, "knotvector"), where + "/knotvector");
            c.points = std::move(pts);
            c.weights = std::move(w);
            return make<BSplineCurveObject>(std::move(c), where, name);
        }
        BSplineSurface s;
        s.degree_u = integer(at(d, where, "degree_u"), where + "/degree_u");
        s.degree_v = integer(at(d, where, "degree_v"), where + "/degree_v");
        s.knots_u = numbers(at(d, where, "knotvector_u"), where + "/knotvector_u");
        s.knots_v = numbers(at(d, where, "knotvector_v"), where + "/knotvector_v");
        int nu = integer(at(d, where, "size_u"), where + "/size_u"), nv = integer(at(d, where, "size_v"), where + "/size_v");
        if (nu < 1 || nv < 1) fail(where, "size_u and size_v must be positive");
        s.n_u = size_t(nu), s.n_v = size_t(nv);
        s.points = std::move(pts);
        s.weights = std::move(w);
        return make<BSplineSurfaceObject>(std::move(s), where, name);
    }

    std::unique_ptr<DataObject> geomdl(const json& j) const {
        const json& shape = at(j, "", "shape");
        const json& type = at(shape, "/shape", "type");
        if (type != "curve" && type != "surface") fail("/shape/type", "expected \"curve\" or \"surface\", got " + type.dump());
        const json& data = at(shape, "/shape", "data");
        if (!data.is_array() || data.empty()) fail("/shape/data", "expected a non-empty array of shapes");
        return group_of(data, "/shape/data", [&](const json& d, const std::string& w) { return geomdl_shape(d, type.get<std::string>(), w); });
    }

    template <class F>
    std::unique_ptr<DataObject> group_of(const json& items, const std::string& where, F&& one) const {
        if (items.size() == 1) return one(items[0], where + "/0");
        auto group = std::make_unique<LoadedGroup>();
        for (size_t i = 0; i < items.size(); ++i) {
            auto obj = one(items[i], where + "/" + std::to_string(i));
            if (obj->name().empty()) obj->set_name(obj->type_name() + " " + std::to_string(i + 1));
            group->members.push_back(std::move(obj));
        }
        return group;
    }

    std::unique_ptr<DataObject> read(const json& j) const {
        if (!j.is_object()) fail("", "expected a JSON object at the top level, got " + std::string(j.type_name()));
        if (has(j, "format")) {
            if (j["format"] != kFormat) fail("/format", std::string("expected \"") + kFormat + "\", got " + j["format"].dump());
            const json& version = at(j, "", "version");
            if (version != 1) fail("/version", "version " + version.dump() + " is not supported (this reader knows version 1)");
            if (!has(j, "objects")) return native(j, "");
            const json& objects = j["objects"];
            if (!objects.is_array() || objects.empty()) fail("/objects", "expected a non-empty array of objects");
            return group_of(objects, "/objects", [&](const json& o, const std::string& w) { return native(o, w); });
        }
        if (has(j, "class") && has(j, "coefficients")) return sibl(j);
        if (has(j, "shape")) return geomdl(j);
        fail("", "not a B-spline description: expected the key \"format\" (openflipper), \"class\" and \"coefficients\" (sibl) or \"shape\" (geomdl)");
    }
};

json numbers_json(const std::vector<double>& v, size_t from = 0, size_t count = std::string::npos) {
    json a = json::array();
    for (size_t i = from; i < v.size() && i - from < count; ++i) a.push_back(v[i]);
    return a;
}

json points_json(const std::vector<double>& p, size_t from, size_t count) {
    json a = json::array();
    for (size_t i = 0; i < count; ++i) a.push_back(numbers_json(p, (from + i) * 3, 3));
    return a;
}

}  // namespace

std::unique_ptr<DataObject> parse_bspline_json(const std::string& text, const std::string& path) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        throw FileFormatError(path, "byte " + std::to_string(e.byte), std::string("invalid JSON: ") + e.what());
    } catch (const json::exception& e) {  // out_of_range: a number beyond a double's range
        throw FileFormatError(path, "", std::string("invalid JSON: ") + e.what());
    }
    return Reader{path}.read(j);
}

std::unique_ptr<DataObject> read_bspline_json(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FileFormatError(path, "", "cannot open the file");
    std::ostringstream s;
    s << in.rdbuf();
    return parse_bspline_json(s.str(), path);
}

std::string bspline_json_text(const DataObject& obj) {
    json j;
    j["format"] = kFormat;
    j["version"] = 1;
    j["type"] = obj.type_name();
    j["name"] = obj.name();
    if (auto* c = as_bspline_curve(&obj)) {
        const BSplineCurve& g = c->curve();
        j["degree"] = g.degree;
        j["knots"] = numbers_json(g.knots);
        j["control_points"] = points_json(g.points, 0, g.size());
        if (g.rational()) j["weights"] = numbers_json(g.weights);
    } else if (auto* s = as_bspline_surface(&obj)) {
        const BSplineSurface& g = s->surface();
        j["degree_u"] = g.degree_u;
        j["degree_v"] = g.degree_v;
        j["knots_u"] = numbers_json(g.knots_u);
        j["knots_v"] = numbers_json(g.knots_v);
        json net = json::array(), w = json::array();
        for (size_t i = 0; i < g.n_u; ++i) {
            net.push_back(points_json(g.points, i * g.n_v, g.n_v));
            if (g.rational()) w.push_back(numbers_json(g.weights, i * g.n_v, g.n_v));
        }
        j["control_points"] = std::move(net);
        if (g.rational()) j["weights"] = std::move(w);
    } else {
        throw InvalidInput("the B-spline JSON writer takes a BSplineCurve or BSplineSurface, got a " + obj.type_name());
    }
    return j.dump(1) + "\n";
}

void write_bspline_json(const DataObject& obj, const std::string& path) {
    std::string text = bspline_json_text(obj);
    std::ofstream out(path, std::ios::binary);
    if (!out) throw FileSystemError(path, errno ? errno : EIO, "cannot create the file");
    out << text;
    out.close();
    if (!out) throw FileSystemError(path, errno ? errno : EIO, "cannot write the file");
}

}  // namespace of::io
