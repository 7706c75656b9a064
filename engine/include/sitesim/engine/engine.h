#pragma once
/// Umbrella header of sitesim::engine, the discrete-event kernel.
#include "sitesim/engine/callback.h"
#include "sitesim/engine/event_queue.h"
#include "sitesim/engine/level.h"
#include "sitesim/engine/process.h"
#include "sitesim/engine/random.h"
#include "sitesim/engine/resource.h"
#include "sitesim/engine/signal.h"
#include "sitesim/engine/simulation.h"
#include "sitesim/engine/statistics.h"
#include "sitesim/engine/trace.h"
