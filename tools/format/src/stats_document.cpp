// SPDX-License-Identifier: MIT
#include "ocast/stats_document.hpp"

namespace ocast {

json stats_document(const StatsDocument& s) {
  json pct = json::array();
  for (auto [p, v] : s.percentiles) pct.push_back({{"p", p}, {"value", v}});
  const Summary& m = s.summary;
  json d = document_head("ocast-stats", "ocast-stats");
  d.update({
      {"source", s.source},
      {"variable", {{"name", s.name}, {"units", s.units}, {"long_name", s.long_name}}},
      {"region", region_json(s.region)},
      {"depths_m", s.depths_m},
      {"count", m.count},
      {"missing", s.missing},
      {"min", m.min},
      {"max", m.max},
      {"mean", m.mean},
      {"std", m.std},
      {"variance", m.variance},
      {"skewness", m.skewness},
      {"median", m.median},
      {"percentiles", pct},
      {"histogram", {{"min", m.min}, {"max", m.max}, {"counts", s.histogram}}},
      {"nonlinear",
       {{"L", s.L},
        {"normalized_median", s.normalized_median},
        {"rule", "L = min(32, 1 + 1.7 |skewness|) for skewness < 0, its reciprocal for skewness > 0, 1 at 0 (1.7: "
                 "least-squares fit through the paper's choices L = 4 at skewness -1.64 and L = 6 at -3.0)"}}},
      {"method", "population moments by Terriberry/Pebay one-pass updates in double; percentiles by linear "
                 "interpolation between order statistics"},
  });
  if (!s.weighting.empty()) {
    d["weighting"] = s.weighting;
    d["method"] = "volume-weighted population moments, two passes in double; weighted percentiles by linear interpolation "
                  "between the midpoints of each value's share of the total weight";
  }
  return d;
}

ColourStats read_colour_stats(const json& st) {
  return {st.at("min").get<double>(), st.at("max").get<double>(), st.at("nonlinear").at("L").get<double>()};
}

}  // namespace ocast
