// sitesim::engine — event_queue (being written)
