<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
    <!-- Poisson flows (seed 9, scale 0.6) over 0-40 s, routed by duarouter; written by tools/build_traffic_scenarios.py -->
    <vehicle id="main_exit.0" type="car" depart="1.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.0" type="car" depart="2.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.1" type="car" depart="3.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.2" type="car" depart="4.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.3" type="car" depart="10.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.4" type="car" depart="10.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.0" type="car" depart="11.90" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.1" type="car" depart="12.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="ramp_exit.0" type="car" depart="12.90" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.5" type="car" depart="13.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.0" type="car" depart="16.80" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.6" type="car" depart="20.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.7" type="car" depart="21.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.8" type="car" depart="23.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.9" type="car" depart="27.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.10" type="car" depart="27.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.11" type="car" depart="28.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.1" type="car" depart="31.70" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.12" type="car" depart="32.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.13" type="car" depart="34.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.1" type="car" depart="36.20" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="ramp.2" type="car" depart="38.20" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.14" type="car" depart="39.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.15" type="car" depart="39.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
</routes>
