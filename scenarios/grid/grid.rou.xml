<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
    <!-- randomTrips.py, seed 9, period 0.9 s, fringe factor max, 0-480 s, routed by duarouter; written by tools/build_traffic_scenarios.py -->
    <vehicle id="g0" type="car" depart="0.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g1" type="car" depart="0.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g2" type="car" depart="1.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g3" type="car" depart="2.70" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g4" type="car" depart="3.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g5" type="car" depart="4.50" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g6" type="car" depart="5.40" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g7" type="car" depart="6.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g8" type="car" depart="7.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="g9" type="car" depart="8.10" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g10" type="car" depart="9.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g11" type="car" depart="9.90" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="g12" type="car" depart="10.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="g13" type="car" depart="11.70" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="g14" type="car" depart="12.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g15" type="car" depart="13.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g16" type="car" depart="14.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g17" type="car" depart="15.30" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g18" type="car" depart="16.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g19" type="car" depart="17.10" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g20" type="car" depart="18.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g21" type="car" depart="18.90" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="g22" type="car" depart="19.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g23" type="car" depart="20.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g24" type="car" depart="21.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g25" type="car" depart="22.50" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g26" type="car" depart="23.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g27" type="car" depart="24.30" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="g28" type="car" depart="25.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g29" type="car" depart="26.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g30" type="car" depart="27.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g31" type="car" depart="27.90" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g32" type="car" depart="28.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g33" type="car" depart="29.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g34" type="car" depart="30.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g35" type="car" depart="31.50" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="g36" type="car" depart="32.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g37" type="car" depart="33.30" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g38" type="car" depart="34.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g39" type="car" depart="35.10" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g40" type="car" depart="36.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="g41" type="car" depart="36.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g42" type="car" depart="37.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g43" type="car" depart="38.70" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g44" type="car" depart="39.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g45" type="car" depart="40.50" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="g46" type="car" depart="41.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g47" type="car" depart="42.30" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g48" type="car" depart="43.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g49" type="car" depart="44.10" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g50" type="car" depart="45.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g51" type="car" depart="45.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g52" type="car" depart="46.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g53" type="car" depart="47.70" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g54" type="car" depart="48.60" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g55" type="car" depart="49.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g56" type="car" depart="50.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g57" type="car" depart="51.30" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g58" type="car" depart="52.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g59" type="car" depart="53.10" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g60" type="car" depart="54.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="g61" type="car" depart="54.90" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g62" type="car" depart="55.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g63" type="car" depart="56.70" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g64" type="car" depart="57.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="g65" type="car" depart="58.50" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g66" type="car" depart="59.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g67" type="car" depart="60.30" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="g68" type="car" depart="61.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g69" type="car" depart="62.10" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="g70" type="car" depart="63.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g71" type="car" depart="63.90" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g72" type="car" depart="64.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="g73" type="car" depart="65.70" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g74" type="car" depart="66.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g75" type="car" depart="67.50" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="g76" type="car" depart="68.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="g77" type="car" depart="69.30" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g78" type="car" depart="70.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="g79" type="car" depart="71.10" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g80" type="car" depart="72.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g81" type="car" depart="72.90" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g82" type="car" depart="73.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g83" type="car" depart="74.70" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g84" type="car" depart="75.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g85" type="car" depart="76.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g86" type="car" depart="77.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g87" type="car" depart="78.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g88" type="car" depart="79.20" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g89" type="car" depart="80.10" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="g90" type="car" depart="81.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g91" type="car" depart="81.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g92" type="car" depart="82.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g93" type="car" depart="83.70" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g94" type="car" depart="84.60" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g95" type="car" depart="85.50" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g96" type="car" depart="86.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g97" type="car" depart="87.30" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g98" type="car" depart="88.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g99" type="car" depart="89.10" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="g100" type="car" depart="90.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g101" type="car" depart="90.90" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="g102" type="car" depart="91.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g103" type="car" depart="92.70" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g104" type="car" depart="93.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="g105" type="car" depart="94.50" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g106" type="car" depart="95.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g107" type="car" depart="96.30" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="g108" type="car" depart="97.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g109" type="car" depart="98.10" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g110" type="car" depart="99.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g111" type="car" depart="99.90" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g112" type="car" depart="100.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g113" type="car" depart="101.70" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g114" type="car" depart="102.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g115" type="car" depart="103.50" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g116" type="car" depart="104.40" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g117" type="car" depart="105.30" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g118" type="car" depart="106.20" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="g119" type="car" depart="107.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g120" type="car" depart="108.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g121" type="car" depart="108.90" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g122" type="car" depart="109.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g123" type="car" depart="110.70" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g124" type="car" depart="111.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g125" type="car" depart="112.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g126" type="car" depart="113.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g127" type="car" depart="114.30" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="g128" type="car" depart="115.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g129" type="car" depart="116.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g130" type="car" depart="117.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="g131" type="car" depart="117.90" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g132" type="car" depart="118.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g133" type="car" depart="119.70" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g134" type="car" depart="120.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g135" type="car" depart="121.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g136" type="car" depart="122.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g137" type="car" depart="123.30" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g138" type="car" depart="124.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g139" type="car" depart="125.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g140" type="car" depart="126.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g141" type="car" depart="126.90" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g142" type="car" depart="127.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g143" type="car" depart="128.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g144" type="car" depart="129.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g145" type="car" depart="130.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g146" type="car" depart="131.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="g147" type="car" depart="132.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g148" type="car" depart="133.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g149" type="car" depart="134.10" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="g150" type="car" depart="135.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g151" type="car" depart="135.90" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="g152" type="car" depart="136.80" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g153" type="car" depart="137.70" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="g154" type="car" depart="138.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g155" type="car" depart="139.50" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g156" type="car" depart="140.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g157" type="car" depart="141.30" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="g158" type="car" depart="142.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g159" type="car" depart="143.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g160" type="car" depart="144.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g161" type="car" depart="144.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g162" type="car" depart="145.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g163" type="car" depart="146.70" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g164" type="car" depart="147.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g165" type="car" depart="148.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g166" type="car" depart="149.40" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="g167" type="car" depart="150.30" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g168" type="car" depart="151.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g169" type="car" depart="152.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g170" type="car" depart="153.00" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g171" type="car" depart="153.90" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g172" type="car" depart="154.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g173" type="car" depart="155.70" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g174" type="car" depart="156.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="g175" type="car" depart="157.50" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="g176" type="car" depart="158.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g177" type="car" depart="159.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="g178" type="car" depart="160.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g179" type="car" depart="161.10" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g180" type="car" depart="162.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g181" type="car" depart="162.90" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="g182" type="car" depart="163.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="g183" type="car" depart="164.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g184" type="car" depart="165.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g185" type="car" depart="166.50" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g186" type="car" depart="167.40" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g187" type="car" depart="168.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g188" type="car" depart="169.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g189" type="car" depart="170.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g190" type="car" depart="171.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g191" type="car" depart="171.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g192" type="car" depart="172.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g193" type="car" depart="173.70" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="g194" type="car" depart="174.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g195" type="car" depart="175.50" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g196" type="car" depart="176.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="g197" type="car" depart="177.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g198" type="car" depart="178.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g199" type="car" depart="179.10" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g200" type="car" depart="180.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g201" type="car" depart="180.90" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g202" type="car" depart="181.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g203" type="car" depart="182.70" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="g204" type="car" depart="183.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="g205" type="car" depart="184.50" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g206" type="car" depart="185.40" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g207" type="car" depart="186.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g208" type="car" depart="187.20" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g209" type="car" depart="188.10" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g210" type="car" depart="189.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="g211" type="car" depart="189.90" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g212" type="car" depart="190.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g213" type="car" depart="191.70" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g214" type="car" depart="192.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g215" type="car" depart="193.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g216" type="car" depart="194.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g217" type="car" depart="195.30" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g218" type="car" depart="196.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g219" type="car" depart="197.10" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g220" type="car" depart="198.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="g221" type="car" depart="198.90" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g222" type="car" depart="199.80" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g223" type="car" depart="200.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g224" type="car" depart="201.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g225" type="car" depart="202.50" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g226" type="car" depart="203.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="g227" type="car" depart="204.30" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g228" type="car" depart="205.20" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g229" type="car" depart="206.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="g230" type="car" depart="207.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g231" type="car" depart="207.90" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g232" type="car" depart="208.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="g233" type="car" depart="209.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g234" type="car" depart="210.60" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g235" type="car" depart="211.50" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="g236" type="car" depart="212.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="g237" type="car" depart="213.30" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="g238" type="car" depart="214.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g239" type="car" depart="215.10" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g240" type="car" depart="216.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g241" type="car" depart="216.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g242" type="car" depart="217.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g243" type="car" depart="218.70" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g244" type="car" depart="219.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="g245" type="car" depart="220.50" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g246" type="car" depart="221.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g247" type="car" depart="222.30" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g248" type="car" depart="223.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g249" type="car" depart="224.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g250" type="car" depart="225.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g251" type="car" depart="225.90" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g252" type="car" depart="226.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="g253" type="car" depart="227.70" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g254" type="car" depart="228.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g255" type="car" depart="229.50" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="g256" type="car" depart="230.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="g257" type="car" depart="231.30" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="g258" type="car" depart="232.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g259" type="car" depart="233.10" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g260" type="car" depart="234.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="g261" type="car" depart="234.90" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g262" type="car" depart="235.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1E2 E2right2"/>
    </vehicle>
    <vehicle id="g263" type="car" depart="236.70" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g264" type="car" depart="237.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g265" type="car" depart="238.50" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g266" type="car" depart="239.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g267" type="car" depart="240.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g268" type="car" depart="241.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g269" type="car" depart="242.10" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g270" type="car" depart="243.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="g271" type="car" depart="243.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g272" type="car" depart="244.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="g273" type="car" depart="245.70" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g274" type="car" depart="246.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g275" type="car" depart="247.50" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g276" type="car" depart="248.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g277" type="car" depart="249.30" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g278" type="car" depart="250.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g279" type="car" depart="251.10" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g280" type="car" depart="252.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g281" type="car" depart="252.90" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g282" type="car" depart="253.80" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g283" type="car" depart="254.70" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g284" type="car" depart="255.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g285" type="car" depart="256.50" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="g286" type="car" depart="257.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g287" type="car" depart="258.30" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="g288" type="car" depart="259.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g289" type="car" depart="260.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g290" type="car" depart="261.00" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g291" type="car" depart="261.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g292" type="car" depart="262.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g293" type="car" depart="263.70" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g294" type="car" depart="264.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g295" type="car" depart="265.50" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="g296" type="car" depart="266.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g297" type="car" depart="267.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g298" type="car" depart="268.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g299" type="car" depart="269.10" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g300" type="car" depart="270.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="g301" type="car" depart="270.90" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g302" type="car" depart="271.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g303" type="car" depart="272.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g304" type="car" depart="273.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g305" type="car" depart="274.50" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g306" type="car" depart="275.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g307" type="car" depart="276.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g308" type="car" depart="277.20" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g309" type="car" depart="278.10" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="g310" type="car" depart="279.00" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="g311" type="car" depart="279.90" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="g312" type="car" depart="280.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="g313" type="car" depart="281.70" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g314" type="car" depart="282.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g315" type="car" depart="283.50" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g316" type="car" depart="284.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g317" type="car" depart="285.30" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g318" type="car" depart="286.20" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g319" type="car" depart="287.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g320" type="car" depart="288.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g321" type="car" depart="288.90" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g322" type="car" depart="289.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="g323" type="car" depart="290.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g324" type="car" depart="291.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g325" type="car" depart="292.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g326" type="car" depart="293.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="g327" type="car" depart="294.30" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g328" type="car" depart="295.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="g329" type="car" depart="296.10" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="g330" type="car" depart="297.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="g331" type="car" depart="297.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g332" type="car" depart="298.80" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g333" type="car" depart="299.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g334" type="car" depart="300.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g335" type="car" depart="301.50" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="g336" type="car" depart="302.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="g337" type="car" depart="303.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g338" type="car" depart="304.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g339" type="car" depart="305.10" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g340" type="car" depart="306.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g341" type="car" depart="306.90" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="g342" type="car" depart="307.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="g343" type="car" depart="308.70" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g344" type="car" depart="309.60" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g345" type="car" depart="310.50" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g346" type="car" depart="311.40" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g347" type="car" depart="312.30" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="g348" type="car" depart="313.20" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g349" type="car" depart="314.10" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g350" type="car" depart="315.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g351" type="car" depart="315.90" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g352" type="car" depart="316.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="g353" type="car" depart="317.70" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g354" type="car" depart="318.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g355" type="car" depart="319.50" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g356" type="car" depart="320.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="g357" type="car" depart="321.30" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="g358" type="car" depart="322.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g359" type="car" depart="323.10" departLane="best" departSpeed="max">
        <route edges="right1E1 E1E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="g360" type="car" depart="324.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g361" type="car" depart="324.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g362" type="car" depart="325.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g363" type="car" depart="326.70" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="g364" type="car" depart="327.60" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g365" type="car" depart="328.50" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g366" type="car" depart="329.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g367" type="car" depart="330.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g368" type="car" depart="331.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g369" type="car" depart="332.10" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g370" type="car" depart="333.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g371" type="car" depart="333.90" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g372" type="car" depart="334.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="g373" type="car" depart="335.70" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g374" type="car" depart="336.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g375" type="car" depart="337.50" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g376" type="car" depart="338.40" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g377" type="car" depart="339.30" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g378" type="car" depart="340.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g379" type="car" depart="341.10" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g380" type="car" depart="342.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g381" type="car" depart="342.90" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g382" type="car" depart="343.80" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="g383" type="car" depart="344.70" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g384" type="car" depart="345.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g385" type="car" depart="346.50" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g386" type="car" depart="347.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g387" type="car" depart="348.30" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="g388" type="car" depart="349.20" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g389" type="car" depart="350.10" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g390" type="car" depart="351.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g391" type="car" depart="351.90" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g392" type="car" depart="352.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="g393" type="car" depart="353.70" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A4 A4top0"/>
    </vehicle>
    <vehicle id="g394" type="car" depart="354.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g395" type="car" depart="355.50" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g396" type="car" depart="356.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g397" type="car" depart="357.30" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g398" type="car" depart="358.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g399" type="car" depart="359.10" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="g400" type="car" depart="360.00" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g401" type="car" depart="360.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g402" type="car" depart="361.80" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g403" type="car" depart="362.70" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g404" type="car" depart="363.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g405" type="car" depart="364.50" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g406" type="car" depart="365.40" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g407" type="car" depart="366.30" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="g408" type="car" depart="367.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g409" type="car" depart="368.10" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g410" type="car" depart="369.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g411" type="car" depart="369.90" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g412" type="car" depart="370.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g413" type="car" depart="371.70" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="g414" type="car" depart="372.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4C4 C4B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g415" type="car" depart="373.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g416" type="car" depart="374.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g417" type="car" depart="375.30" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="g418" type="car" depart="376.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0E1 E1E2 E2E3 E3right3"/>
    </vehicle>
    <vehicle id="g419" type="car" depart="377.10" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="g420" type="car" depart="378.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g421" type="car" depart="378.90" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="g422" type="car" depart="379.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g423" type="car" depart="380.70" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0D1 D1D2 D2D3 D3D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="g424" type="car" depart="381.60" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g425" type="car" depart="382.50" departLane="best" departSpeed="max">
        <route edges="right4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g426" type="car" depart="383.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g427" type="car" depart="384.30" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g428" type="car" depart="385.20" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="g429" type="car" depart="386.10" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g430" type="car" depart="387.00" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="g431" type="car" depart="387.90" departLane="best" departSpeed="max">
        <route edges="right3E3 E3E2 E2E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="g432" type="car" depart="388.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="g433" type="car" depart="389.70" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g434" type="car" depart="390.60" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0right0"/>
    </vehicle>
    <vehicle id="g435" type="car" depart="391.50" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g436" type="car" depart="392.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g437" type="car" depart="393.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g438" type="car" depart="394.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g439" type="car" depart="395.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g440" type="car" depart="396.00" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g441" type="car" depart="396.90" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g442" type="car" depart="397.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g443" type="car" depart="398.70" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="g444" type="car" depart="399.60" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g445" type="car" depart="400.50" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g446" type="car" depart="401.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g447" type="car" depart="402.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g448" type="car" depart="403.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g449" type="car" depart="404.10" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g450" type="car" depart="405.00" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g451" type="car" depart="405.90" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="g452" type="car" depart="406.80" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="g453" type="car" depart="407.70" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0D1 D1D2 D2D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g454" type="car" depart="408.60" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3A3 A3A4 A4left4"/>
    </vehicle>
    <vehicle id="g455" type="car" depart="409.50" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="g456" type="car" depart="410.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g457" type="car" depart="411.30" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g458" type="car" depart="412.20" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g459" type="car" depart="413.10" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g460" type="car" depart="414.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="g461" type="car" depart="414.90" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g462" type="car" depart="415.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g463" type="car" depart="416.70" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2right2"/>
    </vehicle>
    <vehicle id="g464" type="car" depart="417.60" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g465" type="car" depart="418.50" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4C4 C4D4 D4E4 E4top4"/>
    </vehicle>
    <vehicle id="g466" type="car" depart="419.40" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g467" type="car" depart="420.30" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g468" type="car" depart="421.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g469" type="car" depart="422.10" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g470" type="car" depart="423.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g471" type="car" depart="423.90" departLane="best" departSpeed="max">
        <route edges="top2C4 C4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g472" type="car" depart="424.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g473" type="car" depart="425.70" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="g474" type="car" depart="426.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g475" type="car" depart="427.50" departLane="best" departSpeed="max">
        <route edges="right2E2 E2E3 E3E4 E4right4"/>
    </vehicle>
    <vehicle id="g476" type="car" depart="428.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g477" type="car" depart="429.30" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g478" type="car" depart="430.20" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4top0"/>
    </vehicle>
    <vehicle id="g479" type="car" depart="431.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="g480" type="car" depart="432.00" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4B4 B4top1"/>
    </vehicle>
    <vehicle id="g481" type="car" depart="432.90" departLane="best" departSpeed="max">
        <route edges="right3E3 E3D3 D3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g482" type="car" depart="433.80" departLane="best" departSpeed="max">
        <route edges="left4A4 A4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g483" type="car" depart="434.70" departLane="best" departSpeed="max">
        <route edges="right0E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g484" type="car" depart="435.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g485" type="car" depart="436.50" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g486" type="car" depart="437.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3E2 E2E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g487" type="car" depart="438.30" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="g488" type="car" depart="439.20" departLane="best" departSpeed="max">
        <route edges="top4E4 E4D4 D4C4 C4top2"/>
    </vehicle>
    <vehicle id="g489" type="car" depart="440.10" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g490" type="car" depart="441.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g491" type="car" depart="441.90" departLane="best" departSpeed="max">
        <route edges="top3D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g492" type="car" depart="442.80" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g493" type="car" depart="443.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="g494" type="car" depart="444.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4top3"/>
    </vehicle>
    <vehicle id="g495" type="car" depart="445.50" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g496" type="car" depart="446.40" departLane="best" departSpeed="max">
        <route edges="right0E0 E0E1 E1D1 D1C1 C1B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g497" type="car" depart="447.30" departLane="best" departSpeed="max">
        <route edges="top1B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g498" type="car" depart="448.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g499" type="car" depart="449.10" departLane="best" departSpeed="max">
        <route edges="right2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g500" type="car" depart="450.00" departLane="best" departSpeed="max">
        <route edges="right1E1 E1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g501" type="car" depart="450.90" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1E1 E1E0 E0right0"/>
    </vehicle>
    <vehicle id="g502" type="car" depart="451.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g503" type="car" depart="452.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4 A4left4"/>
    </vehicle>
    <vehicle id="g504" type="car" depart="453.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g505" type="car" depart="454.50" departLane="best" departSpeed="max">
        <route edges="top3D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g506" type="car" depart="455.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="g507" type="car" depart="456.30" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="g508" type="car" depart="457.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g509" type="car" depart="458.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="g510" type="car" depart="459.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="g511" type="car" depart="459.90" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4top2"/>
    </vehicle>
    <vehicle id="g512" type="car" depart="460.80" departLane="best" departSpeed="max">
        <route edges="right4E4 E4D4 D4D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="g513" type="car" depart="461.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4top1"/>
    </vehicle>
    <vehicle id="g514" type="car" depart="462.60" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g515" type="car" depart="463.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g516" type="car" depart="464.40" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g517" type="car" depart="465.30" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D4 D4E4 E4right4"/>
    </vehicle>
    <vehicle id="g518" type="car" depart="466.20" departLane="best" departSpeed="max">
        <route edges="top0A4 A4A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="g519" type="car" depart="467.10" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2E2 E2E1 E1right1"/>
    </vehicle>
    <vehicle id="g520" type="car" depart="468.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2right2"/>
    </vehicle>
    <vehicle id="g521" type="car" depart="468.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g522" type="car" depart="469.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 E0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="g523" type="car" depart="470.70" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="g524" type="car" depart="471.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C4 C4top2"/>
    </vehicle>
    <vehicle id="g525" type="car" depart="472.50" departLane="best" departSpeed="max">
        <route edges="top4E4 E4E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g526" type="car" depart="473.40" departLane="best" departSpeed="max">
        <route edges="top2C4 C4C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="g527" type="car" depart="474.30" departLane="best" departSpeed="max">
        <route edges="left4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3right3"/>
    </vehicle>
    <vehicle id="g528" type="car" depart="475.20" departLane="best" departSpeed="max">
        <route edges="top1B4 B4C4 C4D4 D4top3"/>
    </vehicle>
    <vehicle id="g529" type="car" depart="476.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E4 E4top4"/>
    </vehicle>
    <vehicle id="g530" type="car" depart="477.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0E0 E0bottom4"/>
    </vehicle>
    <vehicle id="g531" type="car" depart="477.90" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1E1 E1right1"/>
    </vehicle>
    <vehicle id="g532" type="car" depart="478.80" departLane="best" departSpeed="max">
        <route edges="top0A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="g533" type="car" depart="479.70" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
</routes>
