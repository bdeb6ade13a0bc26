# Reading of Fig. 21: p(f/<f>) of every contact, the ring and bump contacts included (default:
# disk-disk contacts only).
reduce: {force_partners: all}
