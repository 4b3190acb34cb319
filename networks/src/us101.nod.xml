<?xml version="1.0" encoding="UTF-8"?>
<!-- US-101 Los Angeles approximation (NGSIM): 640 m, 5 lanes + auxiliary lane Ventura on-ramp to Cahuenga off-ramp. Written by tools/build_networks.py. -->
<nodes>
    <node id="up" x="-200.000" y="0.000" type="priority"/>
    <node id="a" x="0.000" y="0.000" type="priority"/>
    <node id="b" x="130.000" y="0.000" type="priority"/>
    <node id="c" x="430.000" y="0.000" type="priority"/>
    <node id="d" x="640.000" y="0.000" type="priority"/>
    <node id="dn" x="840.000" y="0.000" type="priority"/>
    <node id="ventura" x="-20.000" y="-50.000" type="priority"/>
    <node id="cahuenga" x="580.000" y="-50.000" type="priority"/>
</nodes>
