#pragma once
// Runs an OCC shape computation in a forked child process, so that it can be stopped: OCC's
// UnifySameDomain polls no progress indicator and, on some shapes, runs for many minutes. The
// child hands its shape back as a BRep file in an anonymous memory file (a killed run leaves
// nothing in /tmp; the child dies with its parent). The job reports each finished unit of work
// through `unit_done(byte)` (the bytes come back in `units`); the parent kills the child when one unit takes longer than
// `unit_seconds` or the whole job longer than `total_seconds`. A job's shape shares nothing
// with the caller's shapes (it is read back from the file).
#include <functional>
#include <optional>
#include <string>

#include <TopoDS_Shape.hxx>

namespace nvd::fit {

struct ShapeJobResult {
  std::optional<TopoDS_Shape> shape;  // nullopt: see why
  std::string units;                  // the bytes of the unit_done calls the parent saw, in order
  bool timed_out = false;             // killed at a time limit (why says which)
  std::string why;                    // "did not finish within 10 s", "raised an exception", ...
};

// The job returns its shape, or nullopt for "could not compute it" (why: "could not write its
// result"); an exception it raises is reported as "raised an exception".
using ShapeJob = std::function<std::optional<TopoDS_Shape>(const std::function<void(char)>& unit_done)>;

ShapeJobResult runShapeJobInChild(const ShapeJob& job, double unit_seconds, double total_seconds);

}  // namespace nvd::fit
