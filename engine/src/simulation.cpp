// sitesim::engine — simulation (being written)
