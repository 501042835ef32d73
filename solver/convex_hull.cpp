#include "solver/convex_hull.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace tradeoff {

namespace {

// One Qhull run with `options` ("qhull ..."); returns Qhull's exit code, messages in `messages`.
int run_qhull(const std::vector<double>& coords, int dim, const char* options, std::vector<HullFacet>& out,
              std::string& messages) {
  std::vector<double> points = coords;  // Qhull may scale its input in place
  const int count = static_cast<int>(points.size() / dim);
  // Qhull's messages go to a memory stream so a failure can be reported with them.
  char* message_buffer = nullptr;
  std::size_t message_size = 0;
  FILE* errfile = open_memstream(&message_buffer, &message_size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, errfile);
  std::string flags = options;
  const int exitcode = qh_new_qhull(qh, dim, count, points.data(), False, flags.data(), nullptr, errfile);
  out.clear();
  if (exitcode == 0) {
    facetT* facet;
    vertexT *vertex, **vertexp;
    FORALLfacets {
      HullFacet f;
      f.normal.assign(facet->normal, facet->normal + dim);
      f.offset = facet->offset;
      FOREACHvertex_(facet->vertices) {
        f.vertices.push_back(static_cast<std::uint32_t>(qh_pointid(qh, vertex->point)));
      }
      std::sort(f.vertices.begin(), f.vertices.end());
      out.push_back(std::move(f));
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(errfile);
  messages.assign(message_buffer ? message_buffer : "", message_size);
  std::free(message_buffer);
  return exitcode;
}

}  // namespace

std::vector<HullFacet> convex_hull_facets(const std::vector<double>& coords, int dim) {
  if (dim < 2 || coords.size() % static_cast<std::size_t>(dim) != 0)
    throw std::invalid_argument("convex_hull_facets: bad dimension");
  std::vector<HullFacet> out;
  std::string messages;
  // Default: merged facets (C-0). Should Qhull still report a precision problem, joggling the
  // input (QJ, perturbations of about 1e-11 relative) is the documented fallback.
  int exitcode = run_qhull(coords, dim, "qhull", out, messages);
  if (exitcode != 0) exitcode = run_qhull(coords, dim, "qhull QJ", out, messages);
  if (exitcode != 0)
    throw std::runtime_error("Qhull failed (exit code " + std::to_string(exitcode) + "): " + messages);
  return out;
}

}  // namespace tradeoff
