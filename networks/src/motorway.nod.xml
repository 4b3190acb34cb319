<?xml version="1.0" encoding="UTF-8"?>
<!-- Motorway with on-ramp, off-ramp, lane drop and zipper merge; written by tools/build_traffic_scenarios.py -->
<nodes>
    <node id="n0" x="0.0" y="0.0" type="priority"/>
    <node id="n1" x="1000.0" y="0.0" type="priority"/>
    <node id="n2" x="1300.0" y="0.0" type="priority"/>
    <node id="n3" x="2000.0" y="0.0" type="priority"/>
    <node id="n4" x="2600.0" y="0.0" type="priority"/>
    <node id="n5" x="3200.0" y="0.0" type="zipper"/>
    <node id="n6" x="3700.0" y="0.0" type="priority"/>
    <node id="r0" x="650.0" y="-90.0" type="priority"/>
    <node id="r1" x="2350.0" y="-90.0" type="priority"/>
    <node id="z0" x="2850.0" y="-90.0" type="priority"/>
</nodes>
