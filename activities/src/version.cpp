#include "sitesim/activities/version.h"

namespace sitesim::activities {

const char* version() { return SITESIM_PROJECT_VERSION; }

}  // namespace sitesim::activities
