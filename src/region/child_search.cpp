#include "region/child_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace catoptric {

namespace {

struct Cell {
  double x0, y0, x1, y1;
  std::vector<int> live;  // indices into the candidate list still possible here
};

// The four quarters of c (no candidates yet), in the order the search visits them.
std::array<Cell, 4> quarters(const Cell& c) {
  const double xm = 0.5 * (c.x0 + c.x1), ym = 0.5 * (c.y0 + c.y1);
  return {{{c.x0, c.y0, xm, ym, {}}, {xm, c.y0, c.x1, ym, {}}, {c.x0, ym, xm, c.y1, {}}, {xm, ym, c.x1, c.y1, {}}}};
}

class Search {
 public:
  Search(const ChainBounds& b, const ExtendedChain& c, const std::vector<int>& cand, Vec2 leaf,
         const RegionMask* within, size_t crowded, const SphereBvh* spheres)
      : bounds_(b), chain_(c), cand_(cand), leaf_(leaf), split_above_(leaf * (1 + 1e-9)), strip_(std::min(leaf.x, leaf.y) / 4),
        within_(within), crowded_(crowded),
        spheres_(spheres) {
    out_.candidates.resize(cand.size());
    int most = -1;
    for (size_t i = 0; i < cand.size(); ++i) out_.candidates[i].sphere = cand[i], most = std::max(most, cand[i]);
    slot_.assign(size_t(most + 1), -1);
  }

  ChildSearch run(const Box2& box, Vec2 root) {
    const double w = box.hi.x - box.lo.x, h = box.hi.y - box.lo.y;
    const bool aligned = root.x > 0 && root.y > 0;
    const double side = std::max({w / 4, h / 4, leaf_.x, leaf_.y});
    const int nx = std::max(1, int(aligned ? std::lround(w / root.x) : std::ceil(w / side)));
    const int ny = std::max(1, int(aligned ? std::lround(h / root.y) : std::ceil(h / side)));
    std::vector<int> all(cand_.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = int(i);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        stack_.push_back({box.lo.x + w * i / nx, box.lo.y + h * j / ny, box.lo.x + w * (i + 1) / nx,
                          box.lo.y + h * (j + 1) / ny, all});
    while (!stack_.empty()) {
      Cell c = std::move(stack_.back());
      stack_.pop_back();
      visit(c);
    }
    settle_missed();
    std::vector<CandidateEvidence> kept;
    for (CandidateEvidence& e : out_.candidates)
      if (!e.crossings.empty() || !e.inside.empty() || e.unresolved > 0) kept.push_back(std::move(e));
    out_.candidates = std::move(kept);
    return std::move(out_);
  }

 private:
  void visit(Cell& c) {
    if (within_ && !within_->may_meet(c.x0, c.y0, c.x1, c.y1)) return;
    ++out_.cells;
    ++cell_id_;
    const CellBundle cb = bounds_.cell(c.x0, c.y0, c.x1, c.y1);
    const Bundle<Affine>& rb = cb.affine;
    if (!rb.exists) return;
    std::vector<int> open;
    const Vec2 centre{0.5 * (c.x0 + c.x1), 0.5 * (c.y0 + c.y1)};
    const BundleCone cone = bounds_.cone(cb);
    // A cell up to kConeSplitLeaves leaves across in which the cone test leaves more than
    // kConeCrowded candidates is crowded whatever its gap bounds say: there they decide almost
    // nothing (docs/region-culling.md, "Crowded cells"). Two leaves across, its leaves are
    // sampled for every candidate the cone may reach; larger, it is split for them.
    const size_t cone_crowded = std::max(crowded_, kConeCrowded);
    std::vector<int> reach;
    bool reached = false;  // reach holds the live candidates the cone may reach, in their order
    if (above_leaf(c) && !above_leaf(c, kConeSplitLeaves) && c.live.size() > cone_crowded) {
      for (int k : c.live)
        if (bounds_.may_reach(cone, cand_[k])) reach.push_back(k);
      if (reach.size() > cone_crowded) {
        if (above_leaf(c, 2)) return split(c, std::move(reach));
        ++out_.crowded_cells, ++out_.cone_crowded_cells;
        return sample_down(c, reach);
      }
      reached = true;
    }
    for (int k : reached ? reach : c.live) {
      // X certainly not seen: the cheap test (already taken where reach was made).
      if (!reached && !bounds_.may_reach(cone, cand_[k])) continue;
      const ChainBounds::GapBounds gb = bounds_.gap(cb, cand_[k]);
      const Interval g = gb.value;
      if (g.lo > 0) continue;  // X certainly not seen in this cell
      if (rb.everywhere && g.hi < 0) {
        CandidateEvidence& e = out_.candidates[k];
        e.covers_a_cell = e.seen_beyond_leaves = true;
        e.inside.push_back(centre);
        continue;
      }
      // The zero set lies in a strip narrower than the tolerance: the cell's corners show
      // where it crosses, and anything else of the region in the cell lies within the strip.
      if (gb.strip <= strip_) {
        corners(c, k);
        continue;
      }
      open.push_back(k);
    }
    if (open.empty()) return;
    if (above_leaf(c) && !above_leaf(c, 2) && open.size() > crowded_) {
      ++out_.crowded_cells;
      // A crowded cell just above the leaf size (a mirror's limb, where a pixel's mirror rays
      // fan out over many spheres): its leaves are sampled without bounds of their own, which
      // at that scale decide almost nothing (docs/region-culling.md, "Crowded cells").
      sample_down(c, open);
      return;
    }
    if (above_leaf(c)) {
      split(c, std::move(open));
      return;
    }
    with_list(open, [&] { sample(c, open); });  // a leaf: its own list
  }

  // Wider or taller than `times` leaves.
  bool above_leaf(const Cell& c, double times = 1) const {
    return c.x1 - c.x0 > times * split_above_.x || c.y1 - c.y0 > times * split_above_.y;
  }

  // The leaves under c, as split() and visit() would make them, each sampled for `open`.
  void sample_down(const Cell& c, const std::vector<int>& open) {
    with_list(open, [&] { sample_leaves(c, open); });
  }
  void sample_leaves(const Cell& c, const std::vector<int>& open) {
    if (within_ && !within_->may_meet(c.x0, c.y0, c.x1, c.y1)) return;
    if (!above_leaf(c)) {
      ++out_.cells;
      sample(c, open);
      return;
    }
    for (const Cell& q : quarters(c)) sample_leaves(q, open);
  }

  // The zero set of gap_X in the cell lies within a strip about a line narrower than the
  // tolerance: a line through a square has corners on both sides, so the corners' signs show
  // where the outline crosses (a piece of region thinner than the strip may hide by a corner).
  void corners(const Cell& c, int k) {
    if (corner_cell_ != cell_id_) {
      const Vec2 p[4] = {{c.x0, c.y0}, {c.x1, c.y0}, {c.x1, c.y1}, {c.x0, c.y1}};
      for (int i = 0; i < 4; ++i) corner_p_[i] = p[i], corner_ray_[i] = ray_at(p[i]).ray;
      corner_cell_ = cell_id_;
    }
    CandidateEvidence& e = out_.candidates[k];
    double f[4];
    for (int i = 0; i < 4; ++i) f[i] = chain_.gap(corner_ray_[i], cand_[k]);
    bool any_in = false;
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) % 4;
      if ((f[i] < 0) != (f[j] < 0))
        e.crossings.push_back(f[i] < 0 ? std::make_pair(corner_p_[i], corner_p_[j]) : std::make_pair(corner_p_[j], corner_p_[i]));
      if (f[i] < 0 && !any_in) e.inside.push_back(corner_p_[i]), any_in = true;
    }
    seen(c, e);  // X may lie in the strip here even where no corner shows it
  }

  void seen(const Cell& c, CandidateEvidence& e) const {
    if (above_leaf(c))
      e.seen_beyond_leaves = true;
    else
      e.seen_leaves.push_back({{c.x0, c.y0}, {c.x1, c.y1}});
  }

  void split(const Cell& c, std::vector<int> open) {
    std::array<Cell, 4> q = quarters(c);
    for (int i = 0; i < 3; ++i) q[i].live = open;
    q[3].live = std::move(open);
    for (Cell& cell : q) stack_.push_back(std::move(cell));
  }

  // A leaf: the exact chain at its centre and corners.
  void sample(const Cell& c, const std::vector<int>& open) {
    ++out_.leaves;
    const Vec2 p[5] = {{0.5 * (c.x0 + c.x1), 0.5 * (c.y0 + c.y1)}, {c.x0, c.y0}, {c.x1, c.y0}, {c.x1, c.y1}, {c.x0, c.y1}};
    Ray rays[5];
    bool exists[5];
    rays[0] = chain_.ray(p[0], &exists[0]);
    for (int i = 1; i < 5; ++i) {
      const CachedRay& r = ray_at(p[i]);
      rays[i] = r.ray, exists[i] = r.exists;
    }
    int first_existing = -1;
    for (int i = 0; i < 5 && first_existing < 0; ++i)
      if (exists[i]) first_existing = i;
    // Where many are open (a mirror's limb, where a leaf's rays fan out), the samples each
    // candidate's ray hits (gap < 0) are found through the spheres' boxes each ray meets: a
    // candidate none of the five rays hits has gap >= 0 at all five, and gets what the pairs
    // below would give it, without its five gaps. Those misses are not written one by one: the
    // leaf records its list and its hits, and settle_missed() gives each missed candidate its
    // unresolved leaf and outside sample at the end (docs/region-culling.md, "What a crowded
    // leaf's misses cost"). So a leaf costs its hits, not its list.
    const bool indexed = indexed_list(open);
    hits_.clear();
    if (indexed) {
      for (int i = 0; i < 5; ++i) {
        met_.clear();
        spheres_->boxes_met(rays[i], met_);
        for (int s : met_) {
          if (size_t(s) >= slot_.size() || slot_[size_t(s)] < 0 || !(chain_.gap(rays[i], s) < 0)) continue;
          const size_t j = size_t(slot_[size_t(s)]);
          if (hit_[j] == 0) hits_.push_back(j);
          hit_[j] |= uint8_t(1u << i);
        }
      }
      std::sort(hits_.begin(), hits_.end());  // in the list's order, as the plain search takes them
    }
    bool leaf_open = false;
    size_t unlisted = 0;
    // One candidate's samples: the centre with each corner, and the cell's edges.
    const auto pairs = [&](int k) {
      CandidateEvidence& e = out_.candidates[k];
      double f[5];
      for (int i = 0; i < 5; ++i) f[i] = chain_.gap(rays[i], cand_[k]);
      bool in_found = false, out_found = false, crossing = false;
      static constexpr int kPairs[8][2] = {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {1, 2}, {2, 3}, {3, 4}, {4, 1}};
      for (const auto& pr : kPairs) {
        const int a = pr[0], b = pr[1];
        if ((f[a] < 0) == (f[b] < 0) || !(exists[a] || exists[b])) continue;
        e.crossings.push_back(f[a] < 0 ? std::make_pair(p[a], p[b]) : std::make_pair(p[b], p[a]));
        crossing = true;
      }
      for (int i = 0; i < 5; ++i) {
        if (!exists[i]) continue;
        if (f[i] < 0 && !in_found) e.inside.push_back(p[i]), in_found = true;
        if (f[i] >= 0 && !out_found) e.outside.push_back(p[i]), out_found = true;
      }
      bool any_negative = false;
      for (int i = 0; i < 5; ++i) any_negative = any_negative || f[i] < 0;
      if (!crossing && !any_negative) {
        ++e.unresolved, leaf_open = true;
        out_.open_spheres.push_back(cand_[k]);
      } else {
        seen(c, e);
      }
    };
    if (!indexed) {
      for (int k : open) pairs(k);
    } else {
      // A hit candidate has gap < 0 at a sample, so it is never unresolved here; the missed
      // ones are, each with the first sample where the chain exists as a point outside.
      for (size_t j : hits_) pairs(open[j]);
      const size_t missed = open.size() - hits_.size();
      if (missed > 0) {
        leaf_open = true;
        if (missed > kListedOpen) {
          unlisted = missed;
        } else {
          for (size_t j = 0; j < open.size(); ++j)
            if (hit_[j] == 0) out_.open_spheres.push_back(cand_[open[j]]);
        }
        ++lists_.back().leaves;
        missed_leaves_.push_back({lists_.size() - 1, hits_pool_.size(), hits_.size(), first_existing >= 0,
                                  first_existing >= 0 ? p[first_existing] : Vec2{}});
        hits_pool_.insert(hits_pool_.end(), hits_.begin(), hits_.end());
      }
      for (size_t j : hits_) hit_[j] = 0;
    }
    if (leaf_open) {
      out_.open_leaves.push_back({{c.x0, c.y0}, {c.x1, c.y1}});
      out_.open_begin.push_back(out_.open_spheres.size());
      out_.open_unlisted.push_back(unlisted);
    }
  }

  // Many open candidates, with the spheres' boxes to find their hits: a leaf's samples go
  // through the boxes, not through every candidate.
  bool indexed_list(const std::vector<int>& open) const { return spheres_ && open.size() > crowded_; }
  // Runs `sampling` (the leaves sampled for `open`) with `open`, where it is indexed,
  // registered as one list shared by all those leaves (a crowded cell's, or one leaf): its
  // sphere -> place map is set once for all of them.
  template <class Sampling>
  void with_list(const std::vector<int>& open, Sampling&& sampling) {
    const bool indexed = indexed_list(open);
    if (indexed) begin_list(open);
    sampling();
    if (indexed) end_list(open);
  }
  void begin_list(const std::vector<int>& open) {
    lists_.push_back({pool_.size(), open.size(), 0});
    pool_.insert(pool_.end(), open.begin(), open.end());
    for (size_t j = 0; j < open.size(); ++j) slot_[size_t(cand_[open[j]])] = int(j);
    if (hit_.size() < open.size()) hit_.resize(open.size(), 0);
  }
  void end_list(const std::vector<int>& open) {
    for (int k : open) slot_[size_t(cand_[k])] = -1;
    if (lists_.back().leaves == 0) pool_.resize(lists_.back().begin), lists_.pop_back();
  }

  // The candidates that no sample ray of an indexed leaf hit: each is unresolved there, with the
  // leaf's first sample where the chain exists as a point outside its region. Hundreds per leaf
  // along a protein's limbs; giving them to each candidate's evidence as they came touched a
  // scattered CandidateEvidence per candidate per leaf, and even writing them to one list cost
  // a pass over the list per leaf. Here each list counts its leaves once, each leaf takes back
  // its hits, and only the candidates that have anything to trace (a crossing or a sample
  // inside) get the points, in the order the leaves came.
  void settle_missed() {
    const size_t n = out_.candidates.size();
    std::vector<size_t> count(n, 0);
    for (const MissedList& l : lists_)
      for (size_t j = 0; j < l.size; ++j) count[size_t(pool_[l.begin + j])] += l.leaves;
    for (const MissedLeaf& m : missed_leaves_)
      for (size_t h = 0; h < m.hits; ++h) --count[size_t(pool_[lists_[m.list].begin + hits_pool_[m.hits_begin + h]])];
    std::vector<uint8_t> traced(n, 0);
    for (size_t k = 0; k < n; ++k) {
      CandidateEvidence& e = out_.candidates[k];
      e.unresolved += count[k];
      traced[k] = !e.crossings.empty() || !e.inside.empty();
    }
    // Per list, the places of its candidates with something to trace.
    std::vector<std::vector<size_t>> traced_in(lists_.size());
    for (size_t l = 0; l < lists_.size(); ++l)
      for (size_t j = 0; j < lists_[l].size; ++j)
        if (traced[size_t(pool_[lists_[l].begin + j])]) traced_in[l].push_back(j);
    for (const MissedLeaf& m : missed_leaves_) {
      if (!m.has_point) continue;
      const size_t* hit = hits_pool_.data() + m.hits_begin;
      for (size_t j : traced_in[m.list])
        if (!std::binary_search(hit, hit + m.hits, j))
          out_.candidates[size_t(pool_[lists_[m.list].begin + j])].outside.push_back(m.point);
    }
  }
  struct MissedList {
    size_t begin, size;  // its candidates: pool_[begin .. begin + size)
    size_t leaves;       // the leaves sampled for it with a candidate missed
  };
  struct MissedLeaf {
    size_t list;
    size_t hits_begin, hits;  // the places in the list of the candidates hit: hits_pool_[...]
    bool has_point;           // a sample where the chain exists
    Vec2 point;
  };
  std::vector<int> pool_;
  std::vector<MissedList> lists_;
  std::vector<MissedLeaf> missed_leaves_;
  std::vector<size_t> hits_, hits_pool_;

  // The chain's ray at a cell corner, from a small direct-mapped cache: neighbouring cells
  // share their corners, which the halving gives the same coordinates bit for bit, and the
  // quadtree visits neighbours close together, so most corners are looked up, not traced.
  struct CachedRay {
    double x = NAN, y = NAN;
    Ray ray;
    bool exists = false;
  };
  const CachedRay& ray_at(Vec2 p) {
    uint64_t bx, by;
    std::memcpy(&bx, &p.x, sizeof bx);
    std::memcpy(&by, &p.y, sizeof by);
    CachedRay& e = ray_cache_[size_t(((bx * 0x9E3779B97F4A7C15ull) ^ (by * 0xC2B2AE3D27D4EB4Full)) >> (64 - kCacheBits))];
    if (!(e.x == p.x && e.y == p.y)) e.x = p.x, e.y = p.y, e.ray = chain_.ray(p, &e.exists);
    return e;
  }
  static constexpr int kCacheBits = 9;
  std::array<CachedRay, size_t(1) << kCacheBits> ray_cache_;

  const ChainBounds& bounds_;
  const ExtendedChain& chain_;
  const std::vector<int>& cand_;
  // A cell is split while wider or taller than this: the leaf, with room for the rounding of
  // halved coordinates (an aligned leaf is the grid's rectangle to within an ulp or two).
  Vec2 leaf_, split_above_;
  double strip_;
  const RegionMask* within_;
  size_t crowded_;
  const SphereBvh* spheres_;
  std::vector<int> slot_;     // sphere -> its place in a leaf's open list, -1 elsewhere
  std::vector<int> met_;      // the spheres whose boxes one ray meets
  std::vector<uint8_t> hit_;  // per open candidate: the samples whose rays hit it
  std::vector<Cell> stack_;
  ChildSearch out_;
  size_t cell_id_ = 0;                 // counts the cells visited
  size_t corner_cell_ = ~size_t(0);    // the cell whose corner rays are cached
  Vec2 corner_p_[4];
  Ray corner_ray_[4];
};

}  // namespace

ChildSearch search_children(const ChainBounds& bounds, const ExtendedChain& chain, const Box2& box,
                            const std::vector<int>& candidates, Vec2 leaf, const RegionMask* within,
                            size_t crowded, const SphereBvh* spheres, Vec2 root) {
  return Search(bounds, chain, candidates, leaf, within, crowded, spheres).run(box, root);
}

AlignedBox aligned_search_box(const Box2& box, Vec2 origin, Vec2 leaf) {
  const double larger = std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
  Vec2 side = leaf;
  while (std::max(side.x, side.y) < larger / 4) side *= 2.0;
  const double i0 = std::floor((box.lo.x - origin.x) / side.x), i1 = std::ceil((box.hi.x - origin.x) / side.x);
  const double j0 = std::floor((box.lo.y - origin.y) / side.y), j1 = std::ceil((box.hi.y - origin.y) / side.y);
  AlignedBox out;
  out.box = {{origin.x + i0 * side.x, origin.y + j0 * side.y},
             {origin.x + std::max(i1, i0 + 1) * side.x, origin.y + std::max(j1, j0 + 1) * side.y}};
  out.root = side;
  return out;
}

}  // namespace catoptric
