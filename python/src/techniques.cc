// Descriptor, Technique (a built-in from its spec string) and techniques() (what `vprbench techniques` lists).
#include <memory>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "vprbench/core/error.h"
#include "vprbench/technique/image_technique.h"
#include "vprbench/technique/registry.h"
#include "vprbench/technique/spec.h"

namespace vprbench::python {

namespace {

// A built-in technique as Python holds it; spec_as_given names it in messages.
struct BuiltinTechnique {
  std::shared_ptr<Technique> technique;
  std::string spec_as_given;

  const ImageTechnique& image() const {
    const ImageTechnique* image = technique->image_technique();
    if (!image)
      throw Error("technique '" + spec_as_given + "' has no encoder (it reads precomputed data): use it in run()");
    return *image;
  }
};

Descriptor descriptor_from(py::handle object, const std::string& name) {
  if (py::isinstance<Descriptor>(object)) return object.cast<Descriptor>();
  Descriptor d;
  d.values = array_to_mat(object, name);
  return d;
}

py::dict params_of(const std::string& spec) {
  py::dict out;
  const TechniqueSpec parsed = parse_technique_spec(spec);
  for (const auto& [key, value] : parsed.params) out[py::str(key)] = value;
  return out;
}

}  // namespace

void bind_techniques(py::module_& m) {
  py::class_<Descriptor>(m, "Descriptor", R"doc(
One image's descriptor as a built-in technique makes it: values (rows x D, float32 or float64; most techniques one
row, CoHOG one row per block) and, for some, per-row weights. np.asarray(descriptor) gives the values.)doc")
      .def(py::init([](py::object values, py::object weights) {
             Descriptor d;
             d.values = array_to_mat(values, "values");
             if (!weights.is_none()) d.weights = array_to_mat(weights, "weights");
             return d;
           }),
           py::arg("values"), py::arg("weights") = py::none())
      .def_property_readonly("values", [](const Descriptor& d) { return mat_to_array(d.values); })
      .def_property_readonly("weights",
                             [](const Descriptor& d) -> py::object {
                               if (d.weights.empty()) return py::none();
                               return mat_to_array(d.weights);
                             })
      .def(
          "__array__", [](const Descriptor& d, py::object) { return mat_to_array(d.values); },
          py::arg("dtype") = py::none())
      .def("__repr__", [](const Descriptor& d) {
        return "<vprbench.Descriptor " + std::to_string(d.values.rows) + " x " + std::to_string(d.values.cols) +
               (d.weights.empty() ? "" : " with weights") + ">";
      });

  py::class_<BuiltinTechnique>(m, "Technique", R"doc(
A built-in technique from its spec string, as `vprbench eval --technique` takes it: Technique("cohog:et=0.4").
Raises vprbench.Error on an unknown name or parameter, with the CLI's message.)doc")
      .def(py::init([](const std::string& spec) {
             py::gil_scoped_release release;  // a CNN loads its model
             return BuiltinTechnique{std::shared_ptr<Technique>(create_technique(spec)), spec};
           }),
           py::arg("spec"))
      .def_property_readonly(
          "name", [](const BuiltinTechnique& t) { return t.technique->name(); }, "Short name (tables, file names).")
      .def_property_readonly(
          "spec", [](const BuiltinTechnique& t) { return t.technique->spec(); },
          "The full spec, every parameter with its value, defaults included (what results.json records).")
      .def_property_readonly(
          "params", [](const BuiltinTechnique& t) { return params_of(t.technique->spec()); },
          "The parameters in use, defaults included: {key: value as text}.")
      .def(
          "encode",
          [](const BuiltinTechnique& t, py::object image, const std::string& order) {
            const cv::Mat bgr = image_from(image, order);
            const ImageTechnique& technique = t.image();
            py::gil_scoped_release release;
            return technique.encode(bgr);
          },
          py::arg("image"), py::arg("order") = "rgb",
          "Encodes one uint8 image, (H, W, 3) in `order` ('rgb' or 'bgr') or (H, W) grey, into a Descriptor.")
      .def(
          "match",
          [](const BuiltinTechnique& t, py::object query, py::object refs, const std::string& protocol) {
            const ImageTechnique& technique = t.image();
            const Descriptor q = descriptor_from(query, "query");
            std::vector<Descriptor> map;
            if (py::isinstance<py::array>(refs)) {
              const py::array stack = py::reinterpret_borrow<py::array>(refs);
              if (stack.ndim() != 2) throw Error("refs: expected a list of Descriptors or an (R, D) array");
              for (py::ssize_t i = 0; i < stack.shape(0); ++i)
                map.push_back(descriptor_from(stack[py::int_(i)], "refs[" + std::to_string(i) + "]"));
            } else {
              std::size_t i = 0;
              for (const auto item : refs) map.push_back(descriptor_from(item, "refs[" + std::to_string(i++) + "]"));
            }
            if (map.empty()) throw Error("refs: empty (match needs at least one reference descriptor)");
            const Protocol p = metrics_options_from(protocol, py::none()).protocol;
            py::array_t<double> out(static_cast<py::ssize_t>(map.size()));
            double* row = out.mutable_data();
            {
              py::gil_scoped_release release;
              technique.match_one(q, map, row, p);
            }
            return out;
          },
          py::arg("query"), py::arg("refs"), py::arg("protocol") = "standard",
          "Scores one query Descriptor against a list of reference Descriptors: an (R,) float64 array, higher = "
          "more similar (the technique's own match).")
      .def("__repr__", [](const BuiltinTechnique& t) { return "<vprbench.Technique " + t.technique->spec() + ">"; });

  m.def(
      "techniques",
      [] {
        py::list out;
        for (const auto& entry : technique_registry()) {
          py::list params;
          for (const auto& known : technique_parameters(entry)) {
            py::dict p;
            p["key"] = known.key;
            p["default"] = known.default_value;
            p["help"] = known.help;
            params.append(p);
          }
          py::dict item;
          item["name"] = entry.name;
          item["summary"] = entry.summary;
          item["params"] = params;
          out.append(item);
        }
        return out;
      },
      "What `vprbench techniques` lists: [{name, summary, params: [{key, default, help}]}].");
}

}  // namespace vprbench::python
