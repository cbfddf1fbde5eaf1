# Fast DDS profiles that are not there: every process would fail when it starts.
extends: ../../../configs/standin_7mg.yaml
dds: {profiles_xml: /nonexistent/nmg_profiles.xml}
