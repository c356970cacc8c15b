#pragma once
// Writing generated parts: exact OCC B-Rep text (.brep) and STEP AP214 (.step).
#include <TopoDS_Shape.hxx>
#include <string>

namespace nvd::synth {

// BRepTools text without triangulation; identical shapes give identical text.
std::string brepText(const TopoDS_Shape& shape);
// Each throws nvd::Error naming the path when the file cannot be written.
void writeBrep(const TopoDS_Shape& shape, const std::string& path);
void writeStepAP214(const TopoDS_Shape& shape, const std::string& path);

}  // namespace nvd::synth
