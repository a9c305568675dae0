// SPDX-License-Identifier: MIT
// A NetCDF-4/HDF5 file's metadata walked once in a child process before the reader trusts it.
//
// Corrupt HDF5 metadata can crash libhdf5 itself (Debian 12's 1.10.8 reads out of bounds in
// H5HG_read on a global heap that fuzz_netcdf built; tests/fuzz/corpus/netcdf/
// hdf5_global_heap_overlap.nc). No check of ours can see every such fault before the library
// does, so the child does what the reader will do to the metadata (every group, dimension,
// variable and attribute, and the values of coordinate variables up to 2^20, as the axes are
// read) and the parent refuses the file when the child does not come back cleanly. Classic
// files are not probed: nc3_size.cpp checks their headers itself.
#include <fcntl.h>
#include <netcdf.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "netcdf_file.hpp"

extern "C" void __sanitizer_set_death_callback(void (*)(void)) __attribute__((weak));

namespace ocast {
namespace {

constexpr std::size_t kAxisValues = std::size_t{1} << 20;  // longer axes and attributes are not read

void walk_attributes(int ncid, int varid, int natts) {
  for (int a = 0; a < natts; ++a) {
    char name[NC_MAX_NAME + 1] = {0};
    nc_type type;
    size_t len = 0;
    if (nc_inq_attname(ncid, varid, a, name) != NC_NOERR || nc_inq_att(ncid, varid, name, &type, &len) != NC_NOERR ||
        len > kAxisValues)  // no allocation of what a corrupt count claims
      continue;
    if (type == NC_CHAR) {
      std::string s(len, '\0');
      (void)nc_get_att_text(ncid, varid, name, s.data());
    } else if (type == NC_STRING) {
      std::vector<char*> s(len);
      if (nc_get_att_string(ncid, varid, name, s.data()) == NC_NOERR) nc_free_string(len, s.data());
    } else if (nc::is_numeric(type)) {
      std::vector<double> v(len);
      (void)nc_get_att_double(ncid, varid, name, v.data());
    }
  }
}

void walk_group(int ncid, int depth) {
  int ndims = 0, nvars = 0, natts = 0, unlimited = -1;
  if (nc_inq(ncid, &ndims, &nvars, &natts, &unlimited) != NC_NOERR) return;
  walk_attributes(ncid, NC_GLOBAL, natts);
  std::vector<int> dimids(static_cast<std::size_t>(std::max(ndims, 0)));
  if (ndims > 0 && nc_inq_dimids(ncid, &ndims, dimids.data(), 0) == NC_NOERR)
    for (int d : dimids) {
      char name[NC_MAX_NAME + 1] = {0};
      size_t len = 0;
      (void)nc_inq_dim(ncid, d, name, &len);
    }
  for (int v = 0; v < nvars; ++v) {
    char name[NC_MAX_NAME + 1] = {0};
    nc_type type;
    int vdims = 0, vatts = 0;
    if (nc_inq_varndims(ncid, v, &vdims) != NC_NOERR || vdims < 0 || vdims > NC_MAX_VAR_DIMS) continue;
    std::vector<int> ids(static_cast<std::size_t>(vdims) + 1);
    if (nc_inq_var(ncid, v, name, &type, &vdims, ids.data(), &vatts) != NC_NOERR) continue;
    walk_attributes(ncid, v, vatts);
    size_t len = 0;
    char dim[NC_MAX_NAME + 1] = {0};
    // The values of coordinate variables (1-D, named as their dimension), as the reader reads
    // the axes: all 1-D values made DCW's 25 MB of country borders take 1.25 s more to open.
    if (vdims == 1 && nc::is_numeric(type) && nc_inq_dim(ncid, ids[0], dim, &len) == NC_NOERR &&
        std::strcmp(dim, name) == 0 && len <= kAxisValues) {
      std::vector<double> values(len);
      (void)nc_get_var_double(ncid, v, values.data());
    }
  }
  int ngroups = 0;
  if (depth > 32 || nc_inq_grps(ncid, &ngroups, nullptr) != NC_NOERR || ngroups <= 0) return;
  std::vector<int> groups(static_cast<std::size_t>(ngroups));
  if (nc_inq_grps(ncid, &ngroups, groups.data()) != NC_NOERR) return;
  for (int g : groups) walk_group(g, depth + 1);
}

bool is_classic(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {0};
  in.read(magic, 4);
  return in.good() && magic[0] == 'C' && magic[1] == 'D' && magic[2] == 'F';
}

}  // namespace

std::string probe_hdf5_metadata(const std::string& path) {
  if (is_classic(path)) return "";
  std::fflush(nullptr);  // the child must not write the parent's buffered output a second time
  const pid_t child = fork();
  if (child < 0) return "";  // no child: the reader goes on unprobed, as it did before
  if (child == 0) {
    // A fault in the child is the answer, not a finding: no sanitizer death callback (libFuzzer's
    // would write a crash artifact), default handlers for the crash signals, no atexit handlers.
    if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) signal(sig, SIG_DFL);
    // Its messages too: the parent reads the same file again and reports what it finds.
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) {
      dup2(null, STDOUT_FILENO);
      dup2(null, STDERR_FILENO);
    }
    int ncid = -1;
    if (nc_open(path.c_str(), NC_NOWRITE, &ncid) != NC_NOERR) _exit(0);  // the reader reports it
    walk_group(ncid, 0);
    nc_close(ncid);
    _exit(0);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0)
    if (errno != EINTR) return "";
  if (WIFSIGNALED(status))
    return std::string("the HDF5 library crashed reading its metadata: ") + strsignal(WTERMSIG(status));
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    return "the HDF5 library crashed reading its metadata: exit status " + std::to_string(WEXITSTATUS(status));  // a sanitizer's report
  return "";
}

}  // namespace ocast
