# The stand-in 7-MG run with lossy, delayed, jittery links and a fast
# consensus period, so that the link model decides a lot: used to show that
# the seed alone fixes the outputs.
name: stand-in 7-MG over lossy links
seed: 1
time: {mode: lockstep, control_period_ms: 11.1, emt_step_us: 20, duration_s: 6.0}
communication:
  t_com_ms: 100
  graph: mg_adjacency
  agent_link: {latency_ms: 15, jitter_ms: 30, loss: 0.3}
  relay_link: {latency_ms: 5, jitter_ms: 10, loss: 0.2}
  links:
    - {from: 5, to: 7, latency_ms: 50, loss: 0.5, outages_s: [[1.0, 2.0]]}
microgrids: [{id: 1}, {id: 2}, {id: 3}, {id: 4}, {id: 5}, {id: 6}, {id: 7}]
ibrs:
  - {id: 1, mg: 1}
  - {id: 2, mg: 2}
  - {id: 3, mg: 3}
  - {id: 4, mg: 4}
  - {id: 5, mg: 5}
  - {id: 6, mg: 6}
  - {id: 7, mg: 7}
breakers:
  - {id: 1, mg_a: 1, mg_b: 2}
  - {id: 2, mg_a: 1, mg_b: 4}
  - {id: 3, mg_a: 2, mg_b: 3}
  - {id: 4, mg_a: 4, mg_b: 5}
  - {id: 5, mg_a: 5, mg_b: 6}
  - {id: 6, mg_a: 5, mg_b: 7}
