<?xml version="1.0" encoding="UTF-8"?>
<!-- US-101 Los Angeles approximation (NGSIM): 640 m, 5 lanes + auxiliary lane Ventura on-ramp to Cahuenga off-ramp. Written by tools/build_networks.py. -->
<edges>
    <edge id="us101_up" from="up" to="a" numLanes="5" speed="29.06" priority="10"/>
    <edge id="us101_s1" from="a" to="b" numLanes="5" speed="29.06" priority="10"/>
    <edge id="us101_aux" from="b" to="c" numLanes="6" speed="29.06" priority="10"/>
    <edge id="us101_s3" from="c" to="d" numLanes="5" speed="29.06" priority="10"/>
    <edge id="us101_down" from="d" to="dn" numLanes="5" speed="29.06" priority="10"/>
    <edge id="ventura_on" from="ventura" to="b" numLanes="1" speed="20.12" priority="5" shape="-20.000,-50.000 60.000,-23.000 105.000,-18.000 130.000,-17.600" spreadType="center"/>
    <edge id="cahuenga_off" from="c" to="cahuenga" numLanes="1" speed="20.12" priority="5" shape="430.000,-17.600 455.000,-18.000 500.000,-23.000 580.000,-50.000" spreadType="center"/>
</edges>
