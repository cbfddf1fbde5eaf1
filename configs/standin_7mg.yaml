# Protocol check: the 7-MG topology of the default scenario (BRIEF.md
# section 3) driven by stand-in dynamics instead of the EMT plant and the
# paper's controllers. 15 processes: plant, 7 agents, 6 relays.
name: standin 7-MG protocol check
seed: 1
time:
  mode: lockstep
  control_period_ms: 11.1   # paper: primary and secondary control step
  emt_step_us: 20
  duration_s: 6.0           # 540 control ticks
communication:
  t_com_ms: 1000            # paper Table II
  graph: mg_adjacency
  agent_link: {latency_ms: 0, jitter_ms: 0, loss: 0.0}
  relay_link: {latency_ms: 0, jitter_ms: 0, loss: 0.0}
microgrids:
  - {id: 1, name: MG1}
  - {id: 2, name: MG2}
  - {id: 3, name: MG3}
  - {id: 4, name: MG4}
  - {id: 5, name: MG5}
  - {id: 6, name: MG6}
  - {id: 7, name: MG7}
ibrs:
  - {id: 1, mg: 1}
  - {id: 2, mg: 2}
  - {id: 3, mg: 3}
  - {id: 4, mg: 4}
  - {id: 5, mg: 5}
  - {id: 6, mg: 6}
  - {id: 7, mg: 7}
breakers:
  - {id: 1, name: "13-18", mg_a: 1, mg_b: 2}
  - {id: 2, name: "13-152", mg_a: 1, mg_b: 4}
  - {id: 3, name: "18-135", mg_a: 2, mg_b: 3}
  - {id: 4, name: "60-160", mg_a: 4, mg_b: 5}
  - {id: 5, name: "72-76", mg_a: 5, mg_b: 6}
  - {id: 6, name: "97-197", mg_a: 5, mg_b: 7}
plant: {model: standin}
agents: {model: standin}
