// Runs one SimPy example port (chosen at build time) and prints its trace.
#include <iostream>

#include "simpy_support.h"

int main() {
  sitesim::examples::SITESIM_EXAMPLE(std::cout);
  return 0;
}
