# Reading: Eq. 7 closer to the paper's pure Coulomb bottom friction: the regularisation speed
# below which the force is mu G v / v_reg goes from 1e-5 m/s (a far-field disk creeping at
# v_t ~ 1e-3 feels a viscous, not a Coulomb, drag) to 1e-7 m/s.
#   snakemake --cores 2 checks --configfile config/paper.yaml config/readings/bottom_friction_coulomb.yaml
kernel:
  bottom_friction: {v_reg: 1.0e-7}
