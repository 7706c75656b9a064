// sitesim::engine — signal (being written)
