# A small study (docs/sweeps.md): how T_com and agent-to-agent packet loss
# change when the stand-in NMG closes its breakers. 3 x 2 points x 2 seeds =
# 12 runs of 6 simulated seconds, each a few seconds in one process.
#   nmg sweep configs/sweep_standin_tcom_loss.yaml --out /tmp/sweep-demo --jobs 2
name: stand-in T_com and loss
base: standin_7mg.yaml        # relative to this file
mode: in-process              # the default; dds runs every process over DDS
seeds: 2                      # seeds 1 and 2 at every point
timeout_s: 300                # a run still going after this is killed: status timeout
vary:
  communication.t_com_ms: [500, 1000, 2000]
  communication.agent_link.loss: {from: 0.0, to: 0.2, step: 0.2}
