// sitesim::engine — statistics (being written)
