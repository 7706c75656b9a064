// sitesim::engine — level (being written)
