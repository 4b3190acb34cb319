<?xml version="1.0" encoding="UTF-8"?>
<!-- Single-lane straight road, 20000 m, 40.0 m/s. Written by tools/build_networks.py. -->
<edges>
    <edge id="road" from="start" to="end" numLanes="1" speed="40.00" priority="10"/>
</edges>
