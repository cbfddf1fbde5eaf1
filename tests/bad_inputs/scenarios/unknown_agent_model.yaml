# An agent model name misspelt.
extends: ../../../configs/standin_7mg.yaml
agents: {model: papers}
