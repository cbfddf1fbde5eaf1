# A layout file that is not there.
extends: emt_base.yaml
layout: ../layouts/no_such_layout.yaml
