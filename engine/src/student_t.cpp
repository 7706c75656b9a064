// sitesim::engine — student_t (being written)
