// sitesim::engine — assert (being written)
