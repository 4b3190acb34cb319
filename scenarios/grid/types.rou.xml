<?xml version="1.0" encoding="UTF-8"?>
<!-- SUMO's passenger car; written by tools/build_traffic_scenarios.py -->
<routes>
    <vType id="car" vClass="passenger" color="0,0.4,1"/>
</routes>
