<?xml version="1.0" encoding="UTF-8"?>
<!-- Motorway with on-ramp, off-ramp, lane drop and zipper merge; written by tools/build_traffic_scenarios.py -->
<edges>
    <edge id="mw_a" from="n0" to="n1" numLanes="3" speed="33.33" priority="10"/>
    <edge id="mw_acc" from="n1" to="n2" numLanes="4" speed="33.33" priority="10"/>
    <edge id="mw_b" from="n2" to="n3" numLanes="3" speed="33.33" priority="10"/>
    <edge id="mw_c" from="n3" to="n4" numLanes="3" speed="33.33" priority="10"/>
    <edge id="mw_d" from="n4" to="n5" numLanes="2" speed="27.78" priority="10"/>
    <edge id="mw_e" from="n5" to="n6" numLanes="2" speed="27.78" priority="10"/>
    <edge id="ramp_on" from="r0" to="n1" numLanes="1" speed="22.22" priority="5"/>
    <edge id="ramp_off" from="n3" to="r1" numLanes="1" speed="22.22" priority="5"/>
    <edge id="link_in" from="z0" to="n5" numLanes="1" speed="22.22" priority="5"/>
</edges>
