// SPDX-License-Identifier: MIT
// libFuzzer target: whole NetCDF files (classic, 64-bit offset, NetCDF-4/HDF5) through the CF
// reader the tools use. The input is written to a file and every variable with two or more
// dimensions is read with read_field (and its layer depths): each must be read or refused with an
// ocast::Error (curvilinear ROMS variables also as ocast-stats reads them); a crash, a sanitizer report or any other exception is a finding.
#include <netcdf.h>
#include <unistd.h>

#include <cstdint>
#include <exception>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "ocast/cf.hpp"
#include "ocast/native_grid.hpp"
#include "fuzz_expect.hpp"
#include "ocast/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string file = "/tmp/ocast-fuzz-netcdf-" + std::to_string(getpid()) + ".nc";
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  std::vector<std::string> names;
  int ncid = -1;
  // Only the names come from netCDF directly; the reader opens the file itself (its size check first).
  try {
    ocast::ReadRequest probe;
    probe.variable = "__none__";
    (void)ocast::read_field(file, probe);
  } catch (const ocast::Error& e) {
    if (e.code() != ocast::Exit::variable) return 0;  // refused before any variable is looked up
  } catch (const std::exception& e) {
    std::fprintf(stderr, "escaped: %s\n", e.what());
    __builtin_trap();
  } catch (...) {
    __builtin_trap();
  }
  if (nc_open(file.c_str(), NC_NOWRITE, &ncid) != NC_NOERR) return 0;
  int nvars = 0;
  nc_inq_nvars(ncid, &nvars);
  for (int v = 0; v < nvars && v < 16; ++v) {
    char name[NC_MAX_NAME + 1] = {0};
    int ndims = 0;
    if (nc_inq_varname(ncid, v, name) == NC_NOERR && nc_inq_varndims(ncid, v, &ndims) == NC_NOERR && ndims >= 2) names.push_back(name);
  }
  nc_close(ncid);
  for (const std::string& name : names) {
    ocast::ReadRequest r;
    r.variable = name;
    r.memory_limit = std::size_t{256} << 20;  // the guard must refuse what does not fit
    expect_success_or_refusal([&] {
      (void)ocast::read_field(file, r);
      (void)ocast::read_layer_depths(file, name);
      if (ocast::is_curvilinear(file, name)) (void)ocast::read_native_cells(file, r);  // ocast-stats on ROMS grids
    });
  }
  return 0;
}
