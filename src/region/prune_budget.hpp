// What the reflections a method leaves out may change in any one output pixel, summed.
//
// A reflection whose visible region is under one output pixel is not built (its area keeps its
// parent's escape colour). Alone it changes a pixel by at most its largest possible
// contribution times the share of the pixel it covers; but many such reflections crowd into one
// pixel where mirrors nearly touch (a tight cluster at depth 8), and their errors add up there.
// The budget keeps, per pixel, the sum of those bounds over every left-out reflection whose box
// meets the pixel (its share of a pixel: at most its area, and at most its box's part of the
// pixel), and a reflection is left out only while every pixel of its box has room;
// otherwise it is built. So in every pixel the change from reflections left out for their area
// is at most `budget` (per channel), on top of the contribution pruning's own bound (a
// reflection whose largest contribution is under half a grey level is never traced: at any
// point only one chain is seen, so those add nothing up). docs/stability.md.
#pragma once

#include <cstdint>
#include <unordered_map>

#include "region/region.hpp"

namespace catoptric {

inline constexpr double kDefaultPruneBudget = 2.0 / 255;

class PruneBudget {
 public:
  // `pixel`: width and height of an output pixel in image-plane units; `origin`: a corner of
  // the output's pixel grid (the image's lower left corner).
  PruneBudget(Vec2 pixel, Vec2 origin, double budget = kDefaultPruneBudget);
  // A reflection of visible `area` within `box`, whose largest possible contribution to a
  // channel is `bound`: true (and charged to every pixel the box meets) when each keeps room.
  bool try_leave_out(const BBox2& box, double area, double bound);
  double budget() const { return budget_; }
  // The largest amount charged to any pixel so far.
  double most_charged() const { return most_; }

 private:
  Vec2 pixel_, origin_;
  double budget_, most_ = 0;
  std::unordered_map<uint64_t, double> used_;
};

}  // namespace catoptric
