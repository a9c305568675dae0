// SPDX-License-Identifier: MIT
// Ocean model output on curvilinear grids, as ROMS writes its history files: 2-D longitude and
// latitude (lon_rho, lat_rho, found through the variable's `coordinates` attribute), the wet
// mask, the seabed depth h, the free surface zeta and CF parametric vertical coordinates
// (Appendix D: ocean_s_coordinate_g1/g2, ocean_s_coordinate, ocean_sigma_coordinate) from the
// file's own formula_terms. read_field() (ocast/cf.hpp) resamples such a variable onto the
// regular lon/lat grid and depth levels the scene model draws:
//  - horizontally bilinearly inside the curvilinear cell that holds each regular cell centre
//    (the cell's bilinear map inverted by Newton's method), over the wet corners only;
//  - vertically linearly in true depth within each corner's column (the top and bottom values
//    held up to the surface and down to the seabed);
//  - missing outside the grid, where no corner is wet, and below the local seabed (h
//    interpolated like the values).
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ocast/cf.hpp"

namespace ocast {

// True when `variable` of the NetCDF file lies on 2-D longitude/latitude coordinates. Errors as
// read_field's for a missing file or variable.
bool is_curvilinear(const std::string& file, const std::string& variable);

// Whether the file starts like a NetCDF file (classic CDF or HDF5 signature); whether it has
// 2-D longitude and latitude variables (a curvilinear grid); whether it has a variable `name`.
bool is_netcdf_file(const std::string& file);
bool has_curvilinear_coordinates(const std::string& file);
bool netcdf_has_variable(const std::string& file, const std::string& name);

// The levels read_field resamples a curvilinear variable onto; nullopt when the variable (or,
// when variable is empty, every variable on a parametric vertical coordinate) is not curvilinear.
// read_field refuses (Error(variable)) staggered points, s-coordinates without h and
// formula_terms naming absent variables.
std::optional<std::vector<double>> read_native_layer_depths(const std::string& file, const std::string& variable,
                                                            const std::vector<double>& levels);

// The native cells of one time step inside the request's region and depth_max, each with its
// volume: horizontal area 1/(pm pn) when the file has pm and pn (else from the lon/lat spacing
// on the sphere) times the layer thickness between the midpoints of adjacent levels' depths,
// closed by the free surface and the seabed. `field` carries the names and units (no values).
struct NativeCells {
  std::vector<double> values, weights;  // valid cells only
  std::size_t cells = 0;                // all cells selected, valid or not
  std::string weighting;                // how the weights were made, in words
  Field field;
};
NativeCells read_native_cells(const std::string& file, const ReadRequest& request);

// The pieces, for tests.
enum class SCoordinate { g1, g2, classic, sigma };
struct SLevels {
  SCoordinate kind = SCoordinate::g2;
  std::vector<double> s, C;  // s (or sigma) and the stretching C(k) (g1, g2) per level
  double depth_c = 0, a = 0, b = 0;
};
// Depth (metres below the surface at rest, positive down) of level k in a column with seabed
// depth h and free-surface elevation zeta, by CF Appendix D's formula for the kind.
double s_level_depth(const SLevels& levels, std::size_t k, double h, double zeta);
// (u, v) in [0, 1]^2 at which the bilinear map of the quad (x[0], y[0]) at (0, 0), (1, 0),
// (1, 1), (0, 1) reaches (px, py); nullopt when the point lies outside the quad.
std::optional<std::pair<double, double>> invert_bilinear(const double (&x)[4], const double (&y)[4], double px, double py);

}  // namespace ocast
