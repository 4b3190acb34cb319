<?xml version="1.0" encoding="UTF-8"?>
<!-- Single-lane ring, 8 arc edges, radius 35.0137 m. Written by tools/build_networks.py. -->
<nodes>
    <node id="n0" x="35.014" y="0.000" type="priority"/>
    <node id="n1" x="24.758" y="24.758" type="priority"/>
    <node id="n2" x="0.000" y="35.014" type="priority"/>
    <node id="n3" x="-24.758" y="24.758" type="priority"/>
    <node id="n4" x="-35.014" y="0.000" type="priority"/>
    <node id="n5" x="-24.758" y="-24.758" type="priority"/>
    <node id="n6" x="-0.000" y="-35.014" type="priority"/>
    <node id="n7" x="24.758" y="-24.758" type="priority"/>
</nodes>
