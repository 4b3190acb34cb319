<?xml version="1.0" encoding="UTF-8"?>
<!-- I-80 Emeryville approximation (NGSIM): 500 m, 6 lanes incl. HOV, Powell St on-ramp. Written by tools/build_networks.py. -->
<edges>
    <edge id="i80_up" from="up" to="m0" numLanes="6" speed="29.06" priority="10">
        <lane index="5" allow="hov bus emergency authority"/>
    </edge>
    <edge id="i80_merge" from="m0" to="m1" numLanes="7" speed="29.06" priority="10">
        <lane index="6" allow="hov bus emergency authority"/>
    </edge>
    <edge id="i80_main" from="m1" to="m2" numLanes="6" speed="29.06" priority="10">
        <lane index="5" allow="hov bus emergency authority"/>
    </edge>
    <edge id="i80_down" from="m2" to="dn" numLanes="6" speed="29.06" priority="10">
        <lane index="5" allow="hov bus emergency authority"/>
    </edge>
    <edge id="powell_on" from="powell" to="m0" numLanes="1" speed="20.12" priority="5" shape="-150.000,-50.000 -70.000,-26.000 -25.000,-21.200 0.000,-20.800" spreadType="center"/>
</edges>
