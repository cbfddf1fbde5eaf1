# Study (docs/studies.md): packet loss on the agent-to-agent links from 0 to 50 %, with the
# agent-to-relay links lossless or at 50 %, over 10 seeds (the seed draws which samples are lost):
# 120 runs, about 27 minutes with --jobs 2 on the shared 2-core machine.
#   nice -n 10 nmg sweep configs/sweep_study_link_loss.yaml --out study_link_loss --jobs 2
name: link loss
base: ieee123_nmg7_averaged_study.yaml
seeds: 10
timeout_s: 900
vary:
  communication.relay_link.loss: [0.0, 0.5]
  communication.agent_link.loss: {from: 0.0, to: 0.5, step: 0.1}
