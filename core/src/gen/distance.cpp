#include "distance.hpp"

#include <algorithm>
#include <limits>

namespace hyposcope::gen {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One row or column: d[q] = min_p (q - p)^2 + f[p], by the lower envelope of the parabolas.
void distance1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    if (f[q] == kInf) continue;
    if (f[v[k]] == kInf) {  // only an infinite parabola so far (k is 0): replace it
      v[k] = q;
      continue;
    }
    auto meet = [&](int a) {
      return ((f[q] + double(q) * q) - (f[a] + double(a) * a)) / (2.0 * q - 2.0 * a);
    };
    double s = meet(v[k]);
    while (k > 0 && s <= z[k]) {
      --k;
      s = meet(v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = f[v[k]] == kInf ? kInf : dq * dq + f[v[k]];
  }
}

}  // namespace

void squaredDistanceTransform(std::vector<double>& grid, int w, int h) {
  const int n = std::max(w, h);
  std::vector<double> f, d;
  std::vector<double> z(static_cast<std::size_t>(n) + 1);
  std::vector<int> v(static_cast<std::size_t>(n));
  f.resize(h);
  d.resize(h);
  for (int x = 0; x < w; ++x) {  // columns
    for (int y = 0; y < h; ++y) f[y] = grid[static_cast<std::size_t>(y) * w + x];
    distance1d(f, d, v, z);
    for (int y = 0; y < h; ++y) grid[static_cast<std::size_t>(y) * w + x] = d[y];
  }
  f.resize(w);
  d.resize(w);
  for (int y = 0; y < h; ++y) {  // rows
    for (int x = 0; x < w; ++x) f[x] = grid[static_cast<std::size_t>(y) * w + x];
    distance1d(f, d, v, z);
    for (int x = 0; x < w; ++x) grid[static_cast<std::size_t>(y) * w + x] = d[x];
  }
}

}  // namespace hyposcope::gen
