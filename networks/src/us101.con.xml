<?xml version="1.0" encoding="UTF-8"?>
<!-- US-101 Los Angeles approximation (NGSIM): 640 m, 5 lanes + auxiliary lane Ventura on-ramp to Cahuenga off-ramp. Written by tools/build_networks.py. -->
<connections>
    <connection from="us101_up" to="us101_s1" fromLane="0" toLane="0"/>
    <connection from="us101_s1" to="us101_aux" fromLane="0" toLane="1"/>
    <connection from="us101_aux" to="us101_s3" fromLane="1" toLane="0"/>
    <connection from="us101_s3" to="us101_down" fromLane="0" toLane="0"/>
    <connection from="us101_up" to="us101_s1" fromLane="1" toLane="1"/>
    <connection from="us101_s1" to="us101_aux" fromLane="1" toLane="2"/>
    <connection from="us101_aux" to="us101_s3" fromLane="2" toLane="1"/>
    <connection from="us101_s3" to="us101_down" fromLane="1" toLane="1"/>
    <connection from="us101_up" to="us101_s1" fromLane="2" toLane="2"/>
    <connection from="us101_s1" to="us101_aux" fromLane="2" toLane="3"/>
    <connection from="us101_aux" to="us101_s3" fromLane="3" toLane="2"/>
    <connection from="us101_s3" to="us101_down" fromLane="2" toLane="2"/>
    <connection from="us101_up" to="us101_s1" fromLane="3" toLane="3"/>
    <connection from="us101_s1" to="us101_aux" fromLane="3" toLane="4"/>
    <connection from="us101_aux" to="us101_s3" fromLane="4" toLane="3"/>
    <connection from="us101_s3" to="us101_down" fromLane="3" toLane="3"/>
    <connection from="us101_up" to="us101_s1" fromLane="4" toLane="4"/>
    <connection from="us101_s1" to="us101_aux" fromLane="4" toLane="5"/>
    <connection from="us101_aux" to="us101_s3" fromLane="5" toLane="4"/>
    <connection from="us101_s3" to="us101_down" fromLane="4" toLane="4"/>
    <connection from="ventura_on" to="us101_aux" fromLane="0" toLane="0"/>
    <connection from="us101_aux" to="cahuenga_off" fromLane="0" toLane="0"/>
</connections>
