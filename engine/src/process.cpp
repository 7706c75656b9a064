// sitesim::engine — process (being written)
