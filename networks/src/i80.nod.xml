<?xml version="1.0" encoding="UTF-8"?>
<!-- I-80 Emeryville approximation (NGSIM): 500 m, 6 lanes incl. HOV, Powell St on-ramp. Written by tools/build_networks.py. -->
<nodes>
    <node id="up" x="-200.000" y="0.000" type="priority"/>
    <node id="m0" x="0.000" y="0.000" type="priority"/>
    <node id="m1" x="200.000" y="0.000" type="priority"/>
    <node id="m2" x="500.000" y="0.000" type="priority"/>
    <node id="dn" x="700.000" y="0.000" type="priority"/>
    <node id="powell" x="-150.000" y="-50.000" type="priority"/>
</nodes>
