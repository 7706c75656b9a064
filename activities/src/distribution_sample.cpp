#include "sitesim/activities/distribution_sample.h"

namespace sitesim::activities {

double sample(engine::RandomStream& rng, const Distribution& d) {
  using K = Distribution::Kind;
  switch (d.kind) {
    case K::fixed:
      return d.a;
    case K::exponential:
      return rng.exponential(d.a);
    case K::uniform:
      return rng.uniform(d.a, d.b);
    case K::triangular:
      return rng.triangular(d.a, d.b, d.c);
    case K::normal:
      return rng.normal(d.a, d.b);
    case K::lognormal:
      return rng.lognormal(d.a, d.b);
    case K::pert:
      return rng.pert(d.a, d.b, d.c);
  }
  return d.a;
}

}  // namespace sitesim::activities
