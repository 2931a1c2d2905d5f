// Automatic camera for a molecule: principal axes, longest horizontal, every ball in view.
#pragma once

#include <glm/mat3x3.hpp>
#include <vector>

#include "scene/scene.hpp"

namespace catoptric::import {

struct Framing {
  CameraSpec camera;
  int width = 0, height = 0;
  Vec3 right, up, back;  // the screen's axes in world space (back points towards the eye)
};

// Principal axes of the centres (eigenvectors of their covariance): the largest variance runs
// along the screen's x, the next along y, the view looks along the smallest. Then the molecule
// turns by view_deg about the screen's x, y and z (in that order), and a perspective camera of
// fov_deg (vertical) is placed so that every sphere lies inside the picture with `margin`
// (a fraction of the half-height) to spare. width x height 0 x 0 picks 800 px on the longer
// side and the aspect of the molecule's extent, between 1:2 and 2:1.
Framing frame_spheres(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                      Vec3 view_deg, int width, int height, double fov_deg = 30.0,
                      double margin = 0.06);

// Eigenvectors of a symmetric 3x3 matrix, as columns ordered by decreasing eigenvalue, each with
// its largest-magnitude component positive and the third = first x second (a rotation).
glm::dmat3 principal_axes(const glm::dmat3& symmetric);

}  // namespace catoptric::import
