<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
    <!-- Poisson flows (seed 9, scale 1) over 0-450 s, routed by duarouter; written by tools/build_traffic_scenarios.py -->
    <vehicle id="main_exit.0" type="car" depart="0.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.0" type="car" depart="1.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.1" type="car" depart="1.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.1" type="car" depart="2.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.2" type="car" depart="2.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.0" type="car" depart="3.10" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.0" type="car" depart="4.60" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.3" type="car" depart="6.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.4" type="car" depart="6.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.5" type="car" depart="7.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.1" type="car" depart="10.20" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.6" type="car" depart="12.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.7" type="car" depart="12.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.8" type="car" depart="14.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.2" type="car" depart="15.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.9" type="car" depart="16.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.3" type="car" depart="16.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.10" type="car" depart="16.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.11" type="car" depart="17.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.1" type="car" depart="17.50" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.4" type="car" depart="18.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="link.2" type="car" depart="19.20" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.12" type="car" depart="19.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.13" type="car" depart="20.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.2" type="car" depart="23.20" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.14" type="car" depart="23.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.15" type="car" depart="23.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.3" type="car" depart="24.10" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.16" type="car" depart="24.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.17" type="car" depart="24.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.18" type="car" depart="26.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.19" type="car" depart="31.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.20" type="car" depart="32.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.4" type="car" depart="34.20" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.21" type="car" depart="35.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.5" type="car" depart="36.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.22" type="car" depart="36.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.5" type="car" depart="36.90" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.23" type="car" depart="39.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.24" type="car" depart="39.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.25" type="car" depart="40.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.26" type="car" depart="42.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.6" type="car" depart="43.00" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.7" type="car" depart="43.60" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.8" type="car" depart="43.60" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.6" type="car" depart="44.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.27" type="car" depart="45.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.28" type="car" depart="46.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.29" type="car" depart="46.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.7" type="car" depart="46.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main_exit.8" type="car" depart="47.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.30" type="car" depart="47.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.31" type="car" depart="47.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.32" type="car" depart="48.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.3" type="car" depart="49.10" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main_exit.9" type="car" depart="50.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.33" type="car" depart="51.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.34" type="car" depart="52.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.10" type="car" depart="53.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="link.4" type="car" depart="56.40" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.35" type="car" depart="56.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.36" type="car" depart="60.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.37" type="car" depart="60.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.38" type="car" depart="61.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.39" type="car" depart="63.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.40" type="car" depart="63.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.9" type="car" depart="63.90" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.41" type="car" depart="64.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.10" type="car" depart="64.30" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.11" type="car" depart="65.60" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.12" type="car" depart="67.00" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.11" type="car" depart="67.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="ramp.13" type="car" depart="67.80" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.42" type="car" depart="69.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.43" type="car" depart="69.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.44" type="car" depart="71.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.45" type="car" depart="71.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.46" type="car" depart="73.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.47" type="car" depart="77.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.48" type="car" depart="78.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.49" type="car" depart="78.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.50" type="car" depart="78.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.5" type="car" depart="78.90" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.51" type="car" depart="79.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.52" type="car" depart="79.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.53" type="car" depart="80.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.54" type="car" depart="81.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.14" type="car" depart="81.70" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.55" type="car" depart="86.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.56" type="car" depart="87.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.57" type="car" depart="88.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.58" type="car" depart="90.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.59" type="car" depart="90.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.60" type="car" depart="92.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.61" type="car" depart="92.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.62" type="car" depart="94.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.63" type="car" depart="101.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.12" type="car" depart="101.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.64" type="car" depart="101.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.65" type="car" depart="102.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.66" type="car" depart="104.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.67" type="car" depart="105.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.68" type="car" depart="105.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.6" type="car" depart="108.90" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="link.7" type="car" depart="109.70" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="link.8" type="car" depart="113.60" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main_exit.13" type="car" depart="115.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.69" type="car" depart="116.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.15" type="car" depart="124.50" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.70" type="car" depart="128.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.71" type="car" depart="128.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.72" type="car" depart="131.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.16" type="car" depart="132.90" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.9" type="car" depart="133.40" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main_exit.14" type="car" depart="135.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="ramp.17" type="car" depart="136.90" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.73" type="car" depart="137.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.74" type="car" depart="137.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.75" type="car" depart="139.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.76" type="car" depart="139.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.77" type="car" depart="140.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.78" type="car" depart="143.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.79" type="car" depart="144.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.10" type="car" depart="146.50" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.80" type="car" depart="147.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.81" type="car" depart="147.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.82" type="car" depart="148.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.83" type="car" depart="152.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.18" type="car" depart="154.40" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.84" type="car" depart="154.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.85" type="car" depart="155.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.86" type="car" depart="156.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.15" type="car" depart="159.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="ramp.19" type="car" depart="160.10" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.20" type="car" depart="161.20" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.87" type="car" depart="165.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.88" type="car" depart="167.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.89" type="car" depart="167.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.90" type="car" depart="170.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.21" type="car" depart="170.60" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.91" type="car" depart="171.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.92" type="car" depart="172.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.93" type="car" depart="172.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.94" type="car" depart="173.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.22" type="car" depart="174.20" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.95" type="car" depart="174.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.96" type="car" depart="174.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.23" type="car" depart="176.70" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.97" type="car" depart="176.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.98" type="car" depart="177.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.11" type="car" depart="177.80" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main_exit.16" type="car" depart="178.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="link.12" type="car" depart="179.60" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="ramp.24" type="car" depart="179.80" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.99" type="car" depart="180.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.100" type="car" depart="180.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.101" type="car" depart="183.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.25" type="car" depart="183.70" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.26" type="car" depart="185.30" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.13" type="car" depart="186.50" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.102" type="car" depart="186.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.103" type="car" depart="187.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.104" type="car" depart="190.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.105" type="car" depart="190.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.27" type="car" depart="192.90" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.106" type="car" depart="193.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.107" type="car" depart="194.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.108" type="car" depart="195.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp_exit.0" type="car" depart="198.10" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main_exit.17" type="car" depart="201.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.109" type="car" depart="201.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.110" type="car" depart="202.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.111" type="car" depart="203.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.112" type="car" depart="207.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.113" type="car" depart="208.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.28" type="car" depart="209.10" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.14" type="car" depart="210.80" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.114" type="car" depart="210.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.115" type="car" depart="211.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.116" type="car" depart="215.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.117" type="car" depart="215.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.118" type="car" depart="215.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.29" type="car" depart="215.90" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.30" type="car" depart="215.90" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.15" type="car" depart="217.70" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.119" type="car" depart="223.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.120" type="car" depart="223.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.31" type="car" depart="225.20" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.32" type="car" depart="225.30" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.16" type="car" depart="227.70" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.121" type="car" depart="229.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.33" type="car" depart="230.50" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.18" type="car" depart="232.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main_exit.19" type="car" depart="233.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main_exit.20" type="car" depart="236.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.122" type="car" depart="237.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.21" type="car" depart="239.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.123" type="car" depart="239.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.124" type="car" depart="239.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.125" type="car" depart="239.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.126" type="car" depart="240.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.127" type="car" depart="241.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.128" type="car" depart="243.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.34" type="car" depart="246.60" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.22" type="car" depart="247.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.129" type="car" depart="250.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.130" type="car" depart="250.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.131" type="car" depart="251.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.132" type="car" depart="252.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.133" type="car" depart="253.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.134" type="car" depart="253.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.23" type="car" depart="253.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.135" type="car" depart="254.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.35" type="car" depart="255.60" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.136" type="car" depart="257.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.137" type="car" depart="257.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.24" type="car" depart="257.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.138" type="car" depart="258.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.17" type="car" depart="260.90" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.139" type="car" depart="261.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.18" type="car" depart="262.60" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="link.19" type="car" depart="263.10" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.140" type="car" depart="264.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.141" type="car" depart="264.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.142" type="car" depart="269.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.143" type="car" depart="269.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.144" type="car" depart="272.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.25" type="car" depart="273.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="ramp.36" type="car" depart="274.70" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.145" type="car" depart="275.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.26" type="car" depart="278.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.146" type="car" depart="279.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.20" type="car" depart="280.50" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main_exit.27" type="car" depart="280.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.147" type="car" depart="280.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.148" type="car" depart="281.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.149" type="car" depart="281.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.150" type="car" depart="282.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.151" type="car" depart="283.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.28" type="car" depart="283.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.152" type="car" depart="284.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.153" type="car" depart="285.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.37" type="car" depart="286.00" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.154" type="car" depart="288.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.21" type="car" depart="288.30" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="ramp.38" type="car" depart="288.50" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.155" type="car" depart="288.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.156" type="car" depart="288.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp_exit.1" type="car" depart="288.70" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main_exit.29" type="car" depart="289.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.157" type="car" depart="289.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.39" type="car" depart="289.80" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.22" type="car" depart="290.30" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.158" type="car" depart="290.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.159" type="car" depart="291.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.160" type="car" depart="292.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.161" type="car" depart="293.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.162" type="car" depart="294.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.40" type="car" depart="294.60" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.30" type="car" depart="297.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.163" type="car" depart="300.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.164" type="car" depart="302.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.41" type="car" depart="303.70" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.31" type="car" depart="305.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="ramp.42" type="car" depart="305.80" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.23" type="car" depart="306.40" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.165" type="car" depart="307.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.166" type="car" depart="307.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.43" type="car" depart="309.00" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.24" type="car" depart="309.40" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main_exit.32" type="car" depart="310.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="link.25" type="car" depart="310.60" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main_exit.33" type="car" depart="312.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="link.26" type="car" depart="313.80" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="link.27" type="car" depart="314.10" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main_exit.34" type="car" depart="316.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.167" type="car" depart="317.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.28" type="car" depart="318.80" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="ramp.44" type="car" depart="320.00" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.35" type="car" depart="320.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main_exit.36" type="car" depart="322.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.168" type="car" depart="322.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.45" type="car" depart="323.50" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.169" type="car" depart="323.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.170" type="car" depart="325.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.171" type="car" depart="326.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.37" type="car" depart="329.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="ramp.46" type="car" depart="330.80" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.38" type="car" depart="330.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.172" type="car" depart="331.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.173" type="car" depart="331.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.29" type="car" depart="332.40" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.174" type="car" depart="333.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.175" type="car" depart="335.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.176" type="car" depart="335.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.47" type="car" depart="337.10" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.30" type="car" depart="337.90" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="ramp_exit.2" type="car" depart="338.00" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.177" type="car" depart="338.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.178" type="car" depart="341.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.179" type="car" depart="341.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.39" type="car" depart="342.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="ramp_exit.3" type="car" depart="342.50" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.180" type="car" depart="343.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.181" type="car" depart="344.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.182" type="car" depart="346.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.183" type="car" depart="348.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.184" type="car" depart="348.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.185" type="car" depart="350.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.186" type="car" depart="351.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.40" type="car" depart="351.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main_exit.41" type="car" depart="353.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.187" type="car" depart="355.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.188" type="car" depart="355.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.48" type="car" depart="358.30" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.49" type="car" depart="358.50" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.189" type="car" depart="359.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.50" type="car" depart="360.10" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.190" type="car" depart="362.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.42" type="car" depart="362.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.191" type="car" depart="364.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.43" type="car" depart="365.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="link.31" type="car" depart="367.90" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.192" type="car" depart="368.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.193" type="car" depart="368.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.32" type="car" depart="368.30" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="link.33" type="car" depart="370.00" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.194" type="car" depart="370.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.44" type="car" depart="371.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="link.34" type="car" depart="371.40" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.195" type="car" depart="371.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.51" type="car" depart="372.20" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.196" type="car" depart="374.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.197" type="car" depart="375.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.198" type="car" depart="375.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.199" type="car" depart="375.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.200" type="car" depart="377.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.201" type="car" depart="378.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.202" type="car" depart="378.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.35" type="car" depart="379.10" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.203" type="car" depart="379.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.45" type="car" depart="379.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.204" type="car" depart="380.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.52" type="car" depart="381.00" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.36" type="car" depart="381.10" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="ramp.53" type="car" depart="381.80" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.205" type="car" depart="381.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.206" type="car" depart="381.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.54" type="car" depart="383.00" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.207" type="car" depart="384.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.55" type="car" depart="384.90" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.208" type="car" depart="385.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.209" type="car" depart="388.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.210" type="car" depart="388.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.37" type="car" depart="391.00" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="ramp.56" type="car" depart="391.20" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.46" type="car" depart="392.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.211" type="car" depart="395.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.212" type="car" depart="396.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.38" type="car" depart="397.70" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.213" type="car" depart="404.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.39" type="car" depart="405.50" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="ramp.57" type="car" depart="409.80" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.47" type="car" depart="411.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="ramp.58" type="car" depart="411.70" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.214" type="car" depart="412.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.59" type="car" depart="413.50" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.215" type="car" depart="416.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.216" type="car" depart="416.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.217" type="car" depart="417.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.218" type="car" depart="418.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.219" type="car" depart="421.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.220" type="car" depart="421.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.221" type="car" depart="422.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.222" type="car" depart="422.20" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.40" type="car" depart="422.30" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.223" type="car" depart="422.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.60" type="car" depart="422.80" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.48" type="car" depart="423.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main_exit.49" type="car" depart="425.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="ramp.61" type="car" depart="427.20" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.224" type="car" depart="428.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.50" type="car" depart="432.70" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.225" type="car" depart="435.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="link.41" type="car" depart="436.30" departLane="best" departSpeed="max">
        <route edges="link_in mw_e"/>
    </vehicle>
    <vehicle id="main.226" type="car" depart="436.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.51" type="car" depart="436.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main_exit.52" type="car" depart="436.60" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.227" type="car" depart="439.10" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.228" type="car" depart="440.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.229" type="car" depart="441.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="ramp.62" type="car" depart="442.20" departLane="best" departSpeed="max">
        <route edges="ramp_on mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.230" type="car" depart="442.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.53" type="car" depart="443.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
    <vehicle id="main.231" type="car" depart="444.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.232" type="car" depart="445.30" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.233" type="car" depart="445.90" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.234" type="car" depart="447.40" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.235" type="car" depart="447.80" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main.236" type="car" depart="449.00" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b mw_c mw_d mw_e"/>
    </vehicle>
    <vehicle id="main_exit.54" type="car" depart="449.50" departLane="best" departSpeed="max">
        <route edges="mw_a mw_acc mw_b ramp_off"/>
    </vehicle>
</routes>
