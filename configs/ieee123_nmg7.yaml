# The paper's case (Sec. IV, Fig. 6): black start, synchronization and
# connection of 7 islanded microgrids on the IEEE 123-node feeder, each formed
# by one 1 MVA grid-forming inverter, each IBR and each inter-MG breaker in
# its own process. Every value the paper does not give is named here with its
# source or reason (docs/scenario.md, docs/control.md, docs/inverter.md).
name: IEEE 123 NMG, 7 microgrids (paper Fig. 6)
seed: 1
time:
  mode: lockstep
  control_period_ms: 11.1   # paper Sec. IV: primary and secondary step (22.2 ms unstable there)
  emt_step_us: 5            # switching bridge: 20 steps per 10 kHz carrier period (docs/inverter.md)
  duration_s: 10.0          # paper Fig. 6
communication:
  t_com_ms: 1000            # paper Table II (the graph is the layout's: the MG adjacency)
  agent_link: {latency_ms: 0, jitter_ms: 0, loss: 0.0}
  relay_link: {latency_ms: 0, jitter_ms: 0, loss: 0.0}
# The seven microgrids, their inverters (bus, rating, transformer), the breakers between them
# and the agents' graph: BRIEF.md section 3, an assumption (the paper's ref. [17] is not
# available). Relative to this file; ids are the layout's order (docs/scenario.md, "layout").
layout: ieee123/nmg7_layout.yaml
# p_star/q_star: "the respective islanded MG served load" (paper Sec. IV), as the operator's
# tertiary level determines it beforehand: `nmg served-load` of this file (phasor power flow of
# this plant's circuit, each MG islanded at V*, f*; docs/control.md, "Setpoints"). The
# nominal spot-load sums of BRIEF section 3 differ by up to 9 % (voltage-dependent loads,
# losses, capacitors) and leave Omega disagreeing at connection. tests/models checks both.
ibrs:
  - {id: 1, p_star_kw: 380.4, q_star_kvar: 210.4}
  - {id: 2, p_star_kw: 344.1, q_star_kvar: 188.8}
  - {id: 3, p_star_kw: 689.0, q_star_kvar: 492.1}
  - {id: 4, p_star_kw: 517.4, q_star_kvar: 314.3}
  - {id: 5, p_star_kw: 344.7, q_star_kvar: 188.5}
  - {id: 6, p_star_kw: 783.6, q_star_kvar: -272.5}
  - {id: 7, p_star_kw: 308.3, q_star_kvar: 166.0}
plant:
  model: emt
  emt:
    feeder: ieee123/IEEE123Master.dss   # relative to this file
    bridge: switching                   # or averaged (20 us step)
    # regulator_taps: the IEEE document's published base-case taps (default)
    # v_dc, carrier: BRIEF section 3. grid_current_feedforward: 0.97, not Pogaku's 0.75: measured
    # here, 0.75 and 0.9 leave the swing mode of joined MGs (2.6-4 Hz) growing, 1.0 keeps the
    # islands from passing the sync check; 0.95-0.97 close every breaker stably (docs/results.md).
    inverter: {v_dc_v: 850, carrier_hz: 10000, grid_current_feedforward: 0.97}
agents:
  model: paper
  paper:
    droop: {m_rad_s_per_w: 1.0e-6, n_v_per_var: 3.919e-5}   # Table II: 48 sqrt(2)/sqrt(3) / 1e6
    dapi: {enabled: true, k_s: 1.7, eta: 1.0, kappa_s: 0.1, xi: 0.05}   # BRIEF section 3; xi Table II
    phase_consensus: {d_gain_per_s: 1.0}   # Table II: d in {0, 1}
    soft_start_s: 0.5                      # Sec. IV
    sync_check:                            # Table I "Proposed work"; dwell: BRIEF (GridLAB-D 1.2 s)
      {max_frequency_error_hz: 0.01, max_voltage_error_percent: 1.0, max_phase_sum_deg: 2.5, dwell_s: 1.0}
    consensus_max_age_ms: 2500             # chosen: one lost T_com sample plus 0.5 s
    sync_flag_max_age_ms: 500              # chosen, as the relay's
    # Not in the paper: ANSI 25A voltage matching at the ties (docs/control.md). The Fig. 2 checks
    # hold each PCC at V*; the tie ends still differ by up to 4.2 % in V1. false: as published.
    tie_matching: {enabled: true, gain_per_s: 5.0, max_trim_percent: 2.5, release_s: 1.0}
    hand_over_setpoints: true              # Sec. IV participation factors
    setpoints_from: scenario               # Sec. IV: "determined by the operator at the tertiary level
                                           # beforehand"; consensus: learnt hop by hop (docs/control.md)
relays:
  model: paper
  paper:
    sync_max_age_ms: 500                   # chosen: 45 ticks; refuses a silent agent in 0.5 s
    # Not in the paper: the voltage element of an ANSI 25 check across the breaker; 0: off.
    tie_voltage_check: {max_difference_percent: 2.0}
output:
  decimation: 1
