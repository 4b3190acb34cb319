<?xml version="1.0" encoding="UTF-8"?>
<!-- Single-lane straight road, 20000 m, 40.0 m/s. Written by tools/build_networks.py. -->
<nodes>
    <node id="start" x="0.000" y="0.000" type="priority"/>
    <node id="end" x="20000.000" y="0.000" type="priority"/>
</nodes>
