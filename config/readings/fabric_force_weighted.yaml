# Reading of Fig. 20: each contact's n (x) n weighted by its |f_n| (the stress-like tensor, which
# the paper says behaves "qualitatively the same"); axis of the time-averaged tensor.
reduce: {fabric_weight: force}
