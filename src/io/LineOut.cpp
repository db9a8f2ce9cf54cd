#include "io/LineOut.hpp"

#include <cstdio>

namespace cesf::io {

namespace {
void appendNumber(std::string& out, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  out += buf;
}
void appendTriple(std::string& out, const std::array<Real, 3>& x) {
  for (int d = 0; d < 3; ++d) {
    if (d) out += ',';
    appendNumber(out, x[d]);
  }
}
}  // namespace

std::string formatLineOutCsv(const LineOutSamples& samples, const std::vector<std::string>& names,
                             const std::array<Real, 3>& start, const std::array<Real, 3>& end, Real time) {
  std::string out;
  out.reserve(static_cast<std::size_t>(samples.npoints) * (4 + names.size()) * 24 + 512);
  out += "# cesf line-out\n# time = ";
  appendNumber(out, time);
  out += "\n# start = ";
  appendTriple(out, start);
  out += "\n# end = ";
  appendTriple(out, end);
  out += "\n# npoints = " + std::to_string(samples.npoints) + "\n";
  out += "# s: arc length from start; x,y,z: the point; then the cell average of each field in the cell\n";
  out += "# containing the point (a point on a face belongs to the upper cell); nan: no box covers it\n";
  out += "s,x,y,z";
  for (const std::string& n : names) out += ',' + n;
  out += '\n';
  for (int p = 0; p < samples.npoints; ++p) {
    appendNumber(out, samples.s[p]);
    out += ',';
    appendTriple(out, samples.points[p]);
    for (int n = 0; n < samples.ncomp; ++n) {
      out += ',';
      appendNumber(out, samples.values.empty() ? 0.0 : samples.values[static_cast<std::size_t>(p) * samples.ncomp + n]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace cesf::io
