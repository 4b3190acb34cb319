<?xml version="1.0" encoding="UTF-8"?>
<!-- Motorway with on-ramp, off-ramp, lane drop and zipper merge; written by tools/build_traffic_scenarios.py -->
<connections>
    <connection from="ramp_on" to="mw_acc" fromLane="0" toLane="0"/>
    <connection from="mw_a" to="mw_acc" fromLane="0" toLane="1"/>
    <connection from="mw_a" to="mw_acc" fromLane="1" toLane="2"/>
    <connection from="mw_a" to="mw_acc" fromLane="2" toLane="3"/>
    <connection from="mw_acc" to="mw_b" fromLane="1" toLane="0"/>
    <connection from="mw_acc" to="mw_b" fromLane="2" toLane="1"/>
    <connection from="mw_acc" to="mw_b" fromLane="3" toLane="2"/>
    <connection from="mw_b" to="mw_c" fromLane="0" toLane="0"/>
    <connection from="mw_b" to="mw_c" fromLane="1" toLane="1"/>
    <connection from="mw_b" to="mw_c" fromLane="2" toLane="2"/>
    <connection from="mw_b" to="ramp_off" fromLane="0" toLane="0"/>
    <connection from="mw_c" to="mw_d" fromLane="1" toLane="0"/>
    <connection from="mw_c" to="mw_d" fromLane="2" toLane="1"/>
    <connection from="mw_d" to="mw_e" fromLane="0" toLane="0"/>
    <connection from="mw_d" to="mw_e" fromLane="1" toLane="1"/>
    <connection from="link_in" to="mw_e" fromLane="0" toLane="0"/>
</connections>
