# A heartbeat slower than half the lease: one missed heartbeat would expire it.
extends: ../../../configs/standin_7mg.yaml
dds: {lease_ms: 2000, heartbeat_ms: 1500}
