<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
    <!-- randomTrips.py, seed 9, period 1.8 s, fringe factor max, 0-100 s, routed by duarouter; written by tools/build_traffic_scenarios.py -->
    <vehicle id="g0" type="car" depart="0.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g1" type="car" depart="1.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g2" type="car" depart="3.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g3" type="car" depart="5.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g4" type="car" depart="7.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g5" type="car" depart="9.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g6" type="car" depart="10.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g7" type="car" depart="12.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g8" type="car" depart="14.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="g9" type="car" depart="16.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g10" type="car" depart="18.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g11" type="car" depart="19.80" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="g12" type="car" depart="21.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="g13" type="car" depart="23.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="g14" type="car" depart="25.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g15" type="car" depart="27.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g16" type="car" depart="28.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g17" type="car" depart="30.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g18" type="car" depart="32.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g19" type="car" depart="34.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g20" type="car" depart="36.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g21" type="car" depart="37.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="g22" type="car" depart="39.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g23" type="car" depart="41.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g24" type="car" depart="43.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g25" type="car" depart="45.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g26" type="car" depart="46.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g27" type="car" depart="48.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="g28" type="car" depart="50.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g29" type="car" depart="52.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g30" type="car" depart="54.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g31" type="car" depart="55.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g32" type="car" depart="57.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g33" type="car" depart="59.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g34" type="car" depart="61.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g35" type="car" depart="63.00" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="g36" type="car" depart="64.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g37" type="car" depart="66.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g38" type="car" depart="68.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g39" type="car" depart="70.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g40" type="car" depart="72.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="g41" type="car" depart="73.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g42" type="car" depart="75.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g43" type="car" depart="77.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g44" type="car" depart="79.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g45" type="car" depart="81.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="g46" type="car" depart="82.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g47" type="car" depart="84.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g48" type="car" depart="86.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g49" type="car" depart="88.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g50" type="car" depart="90.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g51" type="car" depart="91.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g52" type="car" depart="93.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g53" type="car" depart="95.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g54" type="car" depart="97.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g55" type="car" depart="99.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
</routes>
