<?xml version="1.0" encoding="UTF-8"?>
<!-- 50 % KIDL: car = car_sumo or car_kidl; written by tools/build_traffic_scenarios.py -->
<routes>
    <vTypeDistribution id="car">
        <vType id="car_sumo" vClass="passenger" color="0,0.4,1" probability="0.5"/>
        <vType id="car_kidl" vClass="passenger" color="1,0,0" probability="0.5">
            <param key="kidl.model" value="default"/>
        </vType>
    </vTypeDistribution>
</routes>
