// The `nvd` Python module: the pipeline's stages on numpy arrays (docs/embedding.md).
//   nvd.udf(points, resolution)                      -> float32 (R, R, R, 4)
//   nvd.boundary(udf, source="analytic")             -> uint8 (R, R, R)
//   nvd.reconstruct(points, resolution=256, ...)     -> dict (model.json's content + "step")
//   nvd.frame(points)                                -> {"center", "scale"} of the grid's frame
// Bad input raises ValueError, any other nvd::Error RuntimeError, both with nvd's one-line
// message. The GIL is released while the GPU and the fitters run.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <utility>

#include "core/error.h"
#include "python/arrays.h"
#include "python/pipeline.h"

namespace py = pybind11;

namespace {

// Input checks raise ValueError rather than the RuntimeError every other nvd::Error becomes.
template <class Fn>
auto inputCheck(Fn&& fn) -> decltype(fn()) {
  try {
    return fn();
  } catch (const nvd::Error& e) {
    throw py::value_error(e.what());
  }
}

struct CanonicalInput {
  nvd::PointCloud points;
  nvd::CanonicalFrame frame;
};

CanonicalInput canonicalInput(const py::object& points, const py::object& normals) {
  CanonicalInput in;
  nvd::PointCloud cloud = nvd::python::pointCloudFromArrays(points, normals);
  in.points = inputCheck([&] { return nvd::python::canonicalPoints(std::move(cloud), "points", in.frame); });
  return in;
}

py::array_t<float> udf(const py::object& points, int resolution, const py::object& normals) {
  CanonicalInput in = canonicalInput(points, normals);
  inputCheck([&] { nvd::python::checkResolution(resolution); });
  nvd::UdfGrid grid;
  {
    py::gil_scoped_release release;
    grid = nvd::python::pointUdf(in.points, resolution);
  }
  return nvd::python::udfToArray(std::move(grid));
}

py::array_t<uint8_t> boundary(const py::object& udf_array, const std::string& source, const std::string& weights) {
  const nvd::UdfGrid grid = nvd::python::udfFromArray(udf_array);
  nvd::BoundaryMask mask;
  {
    py::gil_scoped_release release;
    mask = nvd::python::boundaryMask(grid, source, weights);
  }
  return nvd::python::maskToArray(std::move(mask));
}

py::dict frame(const py::object& points, const py::object& normals) {
  const CanonicalInput in = canonicalInput(points, normals);
  py::dict d;
  d["center"] = py::make_tuple(in.frame.center.x(), in.frame.center.y(), in.frame.center.z());
  d["scale"] = in.frame.scale;
  return d;
}

py::dict reconstruct(const py::object& points, int resolution, const std::string& boundary_source, bool solid,
                     const py::object& normals, uint64_t seed, const std::string& weights) {
  const CanonicalInput in = canonicalInput(points, normals);
  inputCheck([&] { nvd::python::checkResolution(resolution); });
  nvd::python::ReconstructRequest request;
  request.resolution = resolution;
  request.boundary = boundary_source;
  request.weights = weights;
  request.solid = solid;
  request.seed = seed;
  nvd::python::ReconstructResult result;
  {
    py::gil_scoped_release release;
    result = nvd::python::reconstructPoints(in.points, in.frame, request);
  }
  py::dict model = nvd::python::jsonToPython(result.model);
  if (solid) model["step"] = py::bytes(result.step);
  return model;
}

}  // namespace

PYBIND11_MODULE(nvd, m) {
  m.doc() = "nvd: point clouds of mechanical parts to B-Rep CAD (Split-and-Fit) on Vulkan compute";
  m.attr("__version__") = NVD_VERSION;

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const nvd::Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  m.def("udf", &udf, py::arg("points"), py::arg("resolution"), py::arg("normals") = py::none(),
        "Unsigned distance + direction field of a point cloud: float32 (R, R, R, 4) holding d, gx, gy, gz on "
        "the R^3 grid over [-1, 1]^3 of the points' canonical frame (see frame()). Distances are in canonical "
        "units (user units x scale).");
  m.def("boundary", &boundary, py::arg("udf"), py::arg("source") = "analytic", py::arg("weights") = "",
        "Voronoi boundary mask (uint8 (R, R, R), 1 = boundary) of a (R, R, R, 4) UDF grid: source \"analytic\", "
        "\"nvd\" (the network; needs weights=FILE) or the path of a ground-truth .npy.");
  m.def("frame", &frame, py::arg("points"), py::arg("normals") = py::none(),
        "The canonical frame the grid uses for these points: canonical = (user - center) * scale.");
  m.def("reconstruct", &reconstruct, py::arg("points"), py::arg("resolution") = 256,
        py::arg("boundary") = "", py::arg("solid") = true, py::arg("normals") = py::none(),
        py::arg("seed") = 0, py::arg("weights") = "",
        "The whole pipeline (as `nvd reconstruct`; boundary \"\" is its default: \"both\", the network's and "
        "the analytic rule's cells each fitted and the closer-fitting model kept, when weights= is given or "
        "ship and the resolution is a multiple of 16, else \"analytic\"; \"nvd\" alone uses the shipped network): "
        "a dict with model.json's content in user units "
        "(\"surfaces\" with type and parameters, \"curves\", \"vertices\", \"ff\", FE as each curve's "
        "\"surfaces\", EV as its \"vertices\", \"brep\" with \"valid\" and \"volume\") and, with solid=True, "
        "\"step\": the STEP AP214 file's bytes.");
  // A warm context outlives no interpreter: release it before Python (and Vulkan) tear down.
  py::module_::import("atexit").attr("register")(py::cpp_function([] { nvd::python::releaseContext(); }));
  m.def("validation_error_count", &nvd::python::validationErrors,
        "Vulkan validation-layer errors seen so far (NVD_VALIDATION=1 turns the layer on).");
}
