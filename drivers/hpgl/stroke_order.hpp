// The order a pen plotter draws its strokes in: grouped by pen (ascending), and within a pen
// greedy nearest neighbour from the current position, a stroke reversed when its far end is the
// nearer. Of the endpoints left, the nearest is taken; among equally near ones the stroke that
// came first, its start before its end.
//
// order_strokes finds each nearest endpoint in a uniform grid of the endpoints left, rebuilt
// coarser as they are used up, so a plot costs about n log n instead of n^2: a protein's plot
// (PyMOL's 1tii.pdb, 180 000 strokes) spent 50 s in the scan of every stroke left per stroke.
// order_strokes_brute_force is that scan, kept as the oracle; both give the same order.
#pragma once

#include <vector>

#include "hpgl/plot_strokes.hpp"

namespace catoptric::drivers {

void order_strokes(std::vector<Stroke>& strokes, forest::Point home);
void order_strokes_brute_force(std::vector<Stroke>& strokes, forest::Point home);

}  // namespace catoptric::drivers
