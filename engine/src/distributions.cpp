// sitesim::engine — distributions (being written)
