# Reading of Fig. 20: histogram the contact normals themselves (their angle against the radial
# direction at the contact), not a per-disk tensor's axis. The text does not describe this
# quantity; it is measured to locate the paper's triangle (docs/readings.md).
reduce: {fabric_reading: contact_normals}
