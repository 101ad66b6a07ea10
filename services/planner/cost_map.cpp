#include "cost_map.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace slamnav::planner {
namespace {

// 1D lower envelope of parabolas: d[q] = min_p (q - p)^2 + f[p].
void transform_1d(const int64_t* f, int n, int64_t* d, std::vector<int>& v, std::vector<double>& z) {
  v.assign(static_cast<size_t>(n), 0);
  z.assign(static_cast<size_t>(n) + 1, 0.0);
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = 0.0;
    while (true) {
      const int p = v[static_cast<size_t>(k)];
      s = (static_cast<double>(f[q] + static_cast<int64_t>(q) * q) - static_cast<double>(f[p] + static_cast<int64_t>(p) * p)) /
          (2.0 * (q - p));
      if (s <= z[static_cast<size_t>(k)] && k > 0) {
        --k;
        continue;
      }
      break;
    }
    if (s <= z[static_cast<size_t>(k)]) {  // k == 0 and the new parabola is lower everywhere
      v[0] = q;
      z[1] = std::numeric_limits<double>::infinity();
      continue;
    }
    ++k;
    v[static_cast<size_t>(k)] = q;
    z[static_cast<size_t>(k)] = s;
    z[static_cast<size_t>(k) + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[static_cast<size_t>(k) + 1] < q) ++k;
    const int p = v[static_cast<size_t>(k)];
    d[q] = static_cast<int64_t>(q - p) * (q - p) + f[p];
  }
}

}  // namespace

std::vector<int32_t> squared_distance_transform(const std::vector<uint8_t>& blocked, int width, int height, int32_t cap) {
  const int64_t inf = static_cast<int64_t>(width) * width + static_cast<int64_t>(height) * height + 1;
  std::vector<int64_t> g(blocked.size());
  for (size_t i = 0; i < blocked.size(); ++i) g[i] = blocked[i] ? 0 : inf;
  std::vector<int> v;
  std::vector<double> z;
  std::vector<int64_t> f(static_cast<size_t>(std::max(width, height))), d(f.size());
  for (int c = 0; c < width; ++c) {  // columns
    for (int r = 0; r < height; ++r) f[static_cast<size_t>(r)] = g[static_cast<size_t>(r) * static_cast<size_t>(width) + static_cast<size_t>(c)];
    transform_1d(f.data(), height, d.data(), v, z);
    for (int r = 0; r < height; ++r) g[static_cast<size_t>(r) * static_cast<size_t>(width) + static_cast<size_t>(c)] = d[static_cast<size_t>(r)];
  }
  std::vector<int32_t> out(blocked.size());
  for (int r = 0; r < height; ++r) {  // rows
    const size_t base = static_cast<size_t>(r) * static_cast<size_t>(width);
    transform_1d(&g[base], width, d.data(), v, z);
    for (int c = 0; c < width; ++c) out[base + static_cast<size_t>(c)] = static_cast<int32_t>(std::min<int64_t>(cap, d[static_cast<size_t>(c)]));
  }
  return out;
}

CostMap::CostMap(int size) : size_(size), half_((size + 1) / 2) {
  if (size < 3 || size % 2 == 0) throw std::invalid_argument("cost matrix size must be odd and >= 3");
}

void CostMap::compute(const OccupancyMap& map) {
  width_ = static_cast<size_t>(map.geometry().width());
  height_ = static_cast<size_t>(map.geometry().height());
  std::vector<uint8_t> blocked(map.cells().size());
  for (size_t i = 0; i < blocked.size(); ++i) blocked[i] = map[i] == kCellOccupied;
  const int32_t c2 = half_ * half_;
  const auto d2 = squared_distance_transform(blocked, static_cast<int>(width_), static_cast<int>(height_), c2);
  cost_.resize(blocked.size());
  for (size_t i = 0; i < blocked.size(); ++i) cost_[i] = static_cast<uint16_t>(std::max(0, c2 - d2[i]));
}

void CostMap::update(const OccupancyMap& map, int col0, int row0, int col1, int row1) {
  if (static_cast<size_t>(map.geometry().width()) != width_ || static_cast<size_t>(map.geometry().height()) != height_) {
    return compute(map);
  }
  const int w = static_cast<int>(width_), h = static_cast<int>(height_);
  const int reach = half_ - 1;  // blocked cells farther than this add nothing
  const int c0 = std::max(0, col0 - reach), c1 = std::min(w - 1, col1 + reach);
  const int r0 = std::max(0, row0 - reach), r1 = std::min(h - 1, row1 + reach);
  const int32_t c2 = half_ * half_;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      int32_t best = c2;
      for (int dr = -reach; dr <= reach; ++dr) {
        const int rr = r + dr;
        if (rr < 0 || rr >= h) continue;
        for (int dc = -reach; dc <= reach; ++dc) {
          const int cc = c + dc;
          if (cc < 0 || cc >= w || map.at({cc, rr}) != kCellOccupied) continue;
          best = std::min(best, dr * dr + dc * dc);
        }
      }
      cost_[static_cast<size_t>(r) * width_ + static_cast<size_t>(c)] = static_cast<uint16_t>(std::max(0, c2 - best));
    }
  }
}

}  // namespace slamnav::planner
