// sitesim::engine — random (being written)
