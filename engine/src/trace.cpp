// sitesim::engine — trace (being written)
