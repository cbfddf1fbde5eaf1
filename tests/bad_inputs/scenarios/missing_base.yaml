# extends names a base that is not there.
extends: ../../../configs/standin_7mg_old.yaml
name: lost variant
