// sitesim::engine — resource (being written)
