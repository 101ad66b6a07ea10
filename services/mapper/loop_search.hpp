#pragma once
// Loop-closure search: where does a scan fit in a finished submap, anywhere in a wide window
// around a guess? Branch and bound over precomputed multi-resolution grids (Olson 2009;
// Hess et al. 2016, Algorithm 3):
//  - score grid: each cell of the submap scores exp(-d^2 / 2 sigma^2), d the distance from its
//    centre to the nearest reference point (ScanMap::nearest);
//  - level h holds, per cell, the maximum of the score grid over the 2^h x 2^h cells starting
//    there, so a candidate covering 2^h x 2^h translations is bounded by one lookup per point;
//  - candidates (rotation, translation block) are expanded best bound first and dropped when
//    their bound cannot beat the best exact score found. The result is the exact maximum of the
//    mean point score over the window's grid of translations and rotations.
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "scan_map.hpp"
#include "slamnav/common/pose2.hpp"

namespace slamnav::mapper {

struct LoopSearchWindow {
  double xy = 1.0;     // m, half-width of the translations searched
  double theta = 0.3;  // rad, half-width of the rotations searched
};

struct LoopMatch {
  Pose2 pose;          // in the submap's map frame
  double score = 0.0;  // mean point score, 0 .. 1
  bool found = false;  // a pose scored at least the minimum
};

class SubmapSearchGrid {
 public:
  // The grid of `resolution` over the map's reference points within `reach` of any of `near`
  // (the submap's scan positions); `levels`: the coarsest level is 2^(levels - 1) cells wide.
  SubmapSearchGrid(const ScanMap& map, const std::vector<Eigen::Vector2d>& near, double reach,
                   double resolution, int levels, double sigma);

  // The best pose for `points` (robot frame) within `window` of `guess`, when it scores at
  // least `min_score`.
  LoopMatch search(const std::vector<Eigen::Vector2d>& points, const Pose2& guess,
                   const LoopSearchWindow& window, double min_score) const;
  // The same search by trying every pose of the window (the oracle for `search`).
  LoopMatch search_exhaustively(const std::vector<Eigen::Vector2d>& points, const Pose2& guess,
                                const LoopSearchWindow& window) const;
  // Mean score of the points placed at `pose` on the finest level.
  double score(const std::vector<Eigen::Vector2d>& points, const Pose2& pose) const;
  size_t memory_bytes() const;

  // The bytes of the grid over a map whose reference points are among `points` (map frame),
  // with the other arguments as the constructor's (`margin`: the map's nearest_radius), at
  // most: a resume counts the grids it will build.
  static double bytes_over(const std::vector<Eigen::Vector2d>& points,
                           const std::vector<Eigen::Vector2d>& near, double reach, double margin,
                           double resolution, int levels);

 private:
  struct Candidate {
    int rotation = 0, dx = 0, dy = 0, level = 0;  // translation offsets in cells
    double bound = 0.0;
  };
  struct Box {
    Eigen::Vector2d lo{1e300, 1e300}, hi{-1e300, -1e300};  // empty when lo > hi
  };
  // The box of the points within `reach` of any of `near`.
  template <class Points, class Position>
  static Box box_near(const Points& points, Position&& position,
                      const std::vector<Eigen::Vector2d>& near, double reach);
  // Where a grid over `box` lies, padded so that every cell outside it truly bounds zero.
  struct Shape {
    Eigen::Vector2d origin;  // map-frame position of cell (0, 0)'s lower corner
    int cols = 0, rows = 0;
  };
  static Shape shape_over(Box box, double margin, double resolution, int levels);
  struct Rotated {
    std::vector<Eigen::Vector2i> cells;  // the points' cells at the guess translation
    double theta = 0.0;
  };
  std::vector<Rotated> rotations(const std::vector<Eigen::Vector2d>& points, const Pose2& guess,
                                 const LoopSearchWindow& window) const;
  double bound(const Rotated& r, int dx, int dy, int level) const;
  // The score of a cell, 0 .. 255 for 0 .. 1 (a byte per cell: a submap's levels are many).
  int at(int level, int col, int row) const;
  void descend(const std::vector<Rotated>& rotated, const Candidate& c, int window_cells,
               Candidate& best) const;

  double resolution_;
  Eigen::Vector2d origin_;  // map-frame position of cell (0, 0)'s lower corner
  int cols_ = 0, rows_ = 0;
  std::vector<std::vector<uint8_t>> levels_;
};

}  // namespace slamnav::mapper
