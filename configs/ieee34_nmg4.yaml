# A second network of microgrids: the IEEE 34-node feeder as four islanded microgrids
# (docs/ieee34_nmg.md), run as the paper's case is: black start, synchronization and the
# closing of every breaker, each IBR and each breaker in its own process. The controls, the
# time design and the links are the IEEE 123 case's, with its values (the base file); only the
# feeder, its layout, the regulator taps and the setpoints differ.
extends: ieee123_nmg7.yaml
name: IEEE 34 NMG, 4 microgrids
# The four microgrids, their inverters and breakers, and the agents' graph (a star around mg2).
layout: ieee34/nmg4_layout.yaml
# p_star/q_star: each islanded microgrid's served load at V*, f* (`nmg served-load` of this
# file), as for the IEEE 123 case (docs/control.md, "Setpoints").
ibrs:
  - {id: 1, p_star_kw: 334.2, q_star_kvar: 69.3}
  - {id: 2, p_star_kw: 689.6, q_star_kvar: -293.7}
  - {id: 3, p_star_kw: 299.6, q_star_kvar: 182.4}
  - {id: 4, p_star_kw: 430.8, q_star_kvar: 236.1}
plant:
  emt:
    feeder: ieee34/ieee34Mod1.dss
    # Both regulators at neutral: their published taps (12/5/5, 13/11/12) make up for the
    # drop along the 36 miles from the substation, which islands do not have; at those taps the
    # two sides of 854-852 would stand up to 8 % apart (docs/ieee34_nmg.md).
    regulator_taps: "creg1a=0 creg1b=0 creg1c=0 creg2a=0 creg2b=0 creg2c=0"
