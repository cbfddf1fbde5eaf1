# A model section misspelt: no registered agent model is called papr.
extends: ../../../configs/standin_7mg.yaml
agents: {model: standin, papr: {soft_start_s: 1}}
