extends: ../../../configs/standin_7mg.yaml
faults:
  - {short: {bus: "60", phases: ag}, at_s: 1.0, until_s: 1.1}
