# Study (docs/studies.md): the consensus period T_com from 0.25 to 3 s against the latency
# of the agent-to-agent links from 0 to 500 ms (20 runs of about a minute each on the shared
# 2-core machine). 450 and 500 ms sit either side of the agents' 500 ms sync-flag max age.
#   nice -n 10 nmg sweep configs/sweep_study_tcom_latency.yaml --out study_tcom_latency --jobs 2
name: T_com and latency
base: ieee123_nmg7_averaged_study_slow_com.yaml
seeds: 1                # no loss, no jitter: the seed changes nothing
timeout_s: 900
vary:
  communication.t_com_ms: [250, 500, 1000, 2000, 3000]
  communication.agent_link.latency_ms: [0, 250, 450, 500]
