#pragma once
/// @file quality_command.hpp
/// `pillowref quality MESH [-o OUT] [--json REPORT]`: every quality metric
/// (quality/metrics.hpp) of a quad or hex mesh read from a file, printed as
/// minimum, mean, maximum and histogram, and optionally written back with
/// the metrics as cell data.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "../io/mesh_reader.hpp"
#include "../io/mesh_writer.hpp"
#include "../io/output_file.hpp"
#include "../quality/quality_report.hpp"
#include "input_mesh.hpp"
#include "memory_budget.hpp"

namespace pillow::app {

struct QualityRequest {
  std::string mesh;
  std::string output;  ///< .vtu or .vtk with the metrics as cell data
  std::string json;
  std::string max_memory;  ///< --max-memory; empty: the memory available
  bool allow_special_files = false;
};

template <int D>
int run_quality_d(const QualityRequest& q, const io::ReadMesh& m, std::ostream& out);

int run_quality(const QualityRequest& q, std::ostream& out);

extern template int run_quality_d<2>(const QualityRequest& q, const io::ReadMesh& m, std::ostream& out);
extern template int run_quality_d<3>(const QualityRequest& q, const io::ReadMesh& m, std::ostream& out);

}  // namespace pillow::app
