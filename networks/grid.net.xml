<?xml version="1.0" encoding="UTF-8"?>


<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,800.00,800.00" origBoundary="0.00,0.00,800.00,800.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" shape="98.40,107.20 98.05,104.75 97.00,103.00 95.25,101.95 92.80,101.60"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="14.40" shape="98.40,107.20 98.40,92.80"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="8.00" length="14.19" shape="98.40,107.20 98.95,103.35 100.60,100.60 103.35,98.95 107.20,98.40"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="6.51" length="9.03" shape="107.20,101.60 104.75,101.95 103.00,103.00 101.95,104.75 101.60,107.20"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="13.89" length="14.40" shape="107.20,101.60 92.80,101.60"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="8.00" length="4.07" shape="107.20,101.60 103.35,101.05 103.20,100.96"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="8.00" length="10.13" shape="103.20,100.96 100.60,99.40 98.95,96.65 98.40,92.80"/>
    </edge>
    <edge id=":A0_6" function="internal">
        <lane id=":A0_6_0" index="0" speed="6.51" length="9.03" shape="101.60,92.80 101.95,95.25 103.00,97.00 104.75,98.05 107.20,98.40"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="13.89" length="14.40" shape="101.60,92.80 101.60,107.20"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="8.00" length="14.19" shape="101.60,92.80 101.05,96.65 99.40,99.40 96.65,101.05 92.80,101.60"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="6.51" length="9.03" shape="92.80,98.40 95.25,98.05 97.00,97.00 98.05,95.25 98.40,92.80"/>
    </edge>
    <edge id=":A0_10" function="internal">
        <lane id=":A0_10_0" index="0" speed="13.89" length="14.40" shape="92.80,98.40 107.20,98.40"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="8.00" length="4.07" shape="92.80,98.40 96.65,98.95 96.80,99.04"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="8.00" length="10.13" shape="96.80,99.04 99.40,100.60 101.05,103.35 101.60,107.20"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="98.40,257.20 98.05,254.75 97.00,253.00 95.25,251.95 92.80,251.60"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="14.40" shape="98.40,257.20 98.40,242.80"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="8.00" length="14.19" shape="98.40,257.20 98.95,253.35 100.60,250.60 103.35,248.95 107.20,248.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.51" length="9.03" shape="107.20,251.60 104.75,251.95 103.00,253.00 101.95,254.75 101.60,257.20"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="13.89" length="14.40" shape="107.20,251.60 92.80,251.60"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="8.00" length="4.07" shape="107.20,251.60 103.35,251.05 103.20,250.96"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="8.00" length="10.13" shape="103.20,250.96 100.60,249.40 98.95,246.65 98.40,242.80"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.51" length="9.03" shape="101.60,242.80 101.95,245.25 103.00,247.00 104.75,248.05 107.20,248.40"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="13.89" length="14.40" shape="101.60,242.80 101.60,257.20"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="8.00" length="14.19" shape="101.60,242.80 101.05,246.65 99.40,249.40 96.65,251.05 92.80,251.60"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="6.51" length="9.03" shape="92.80,248.40 95.25,248.05 97.00,247.00 98.05,245.25 98.40,242.80"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="13.89" length="14.40" shape="92.80,248.40 107.20,248.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="8.00" length="4.07" shape="92.80,248.40 96.65,248.95 96.80,249.04"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="8.00" length="10.13" shape="96.80,249.04 99.40,250.60 101.05,253.35 101.60,257.20"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" shape="98.40,407.20 98.05,404.75 97.00,403.00 95.25,401.95 92.80,401.60"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="14.40" shape="98.40,407.20 98.40,392.80"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="8.00" length="14.19" shape="98.40,407.20 98.95,403.35 100.60,400.60 103.35,398.95 107.20,398.40"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="6.51" length="9.03" shape="107.20,401.60 104.75,401.95 103.00,403.00 101.95,404.75 101.60,407.20"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="13.89" length="14.40" shape="107.20,401.60 92.80,401.60"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="8.00" length="4.07" shape="107.20,401.60 103.35,401.05 103.20,400.96"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="8.00" length="10.13" shape="103.20,400.96 100.60,399.40 98.95,396.65 98.40,392.80"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="6.51" length="9.03" shape="101.60,392.80 101.95,395.25 103.00,397.00 104.75,398.05 107.20,398.40"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="13.89" length="14.40" shape="101.60,392.80 101.60,407.20"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="8.00" length="14.19" shape="101.60,392.80 101.05,396.65 99.40,399.40 96.65,401.05 92.80,401.60"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="6.51" length="9.03" shape="92.80,398.40 95.25,398.05 97.00,397.00 98.05,395.25 98.40,392.80"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" speed="13.89" length="14.40" shape="92.80,398.40 107.20,398.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="8.00" length="4.07" shape="92.80,398.40 96.65,398.95 96.80,399.04"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="8.00" length="10.13" shape="96.80,399.04 99.40,400.60 101.05,403.35 101.60,407.20"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.51" length="9.03" shape="98.40,557.20 98.05,554.75 97.00,553.00 95.25,551.95 92.80,551.60"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="13.89" length="14.40" shape="98.40,557.20 98.40,542.80"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="8.00" length="14.19" shape="98.40,557.20 98.95,553.35 100.60,550.60 103.35,548.95 107.20,548.40"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="6.51" length="9.03" shape="107.20,551.60 104.75,551.95 103.00,553.00 101.95,554.75 101.60,557.20"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="13.89" length="14.40" shape="107.20,551.60 92.80,551.60"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="8.00" length="4.07" shape="107.20,551.60 103.35,551.05 103.20,550.96"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" speed="8.00" length="10.13" shape="103.20,550.96 100.60,549.40 98.95,546.65 98.40,542.80"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="6.51" length="9.03" shape="101.60,542.80 101.95,545.25 103.00,547.00 104.75,548.05 107.20,548.40"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" speed="13.89" length="14.40" shape="101.60,542.80 101.60,557.20"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="8.00" length="14.19" shape="101.60,542.80 101.05,546.65 99.40,549.40 96.65,551.05 92.80,551.60"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="6.51" length="9.03" shape="92.80,548.40 95.25,548.05 97.00,547.00 98.05,545.25 98.40,542.80"/>
    </edge>
    <edge id=":A3_10" function="internal">
        <lane id=":A3_10_0" index="0" speed="13.89" length="14.40" shape="92.80,548.40 107.20,548.40"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" speed="8.00" length="4.07" shape="92.80,548.40 96.65,548.95 96.80,549.04"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" speed="8.00" length="10.13" shape="96.80,549.04 99.40,550.60 101.05,553.35 101.60,557.20"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="6.51" length="9.03" shape="98.40,707.20 98.05,704.75 97.00,703.00 95.25,701.95 92.80,701.60"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" speed="13.89" length="14.40" shape="98.40,707.20 98.40,692.80"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" speed="8.00" length="14.19" shape="98.40,707.20 98.95,703.35 100.60,700.60 103.35,698.95 107.20,698.40"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="6.51" length="9.03" shape="107.20,701.60 104.75,701.95 103.00,703.00 101.95,704.75 101.60,707.20"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" speed="13.89" length="14.40" shape="107.20,701.60 92.80,701.60"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" speed="8.00" length="4.07" shape="107.20,701.60 103.35,701.05 103.20,700.96"/>
    </edge>
    <edge id=":A4_12" function="internal">
        <lane id=":A4_12_0" index="0" speed="8.00" length="10.13" shape="103.20,700.96 100.60,699.40 98.95,696.65 98.40,692.80"/>
    </edge>
    <edge id=":A4_6" function="internal">
        <lane id=":A4_6_0" index="0" speed="6.51" length="9.03" shape="101.60,692.80 101.95,695.25 103.00,697.00 104.75,698.05 107.20,698.40"/>
    </edge>
    <edge id=":A4_7" function="internal">
        <lane id=":A4_7_0" index="0" speed="13.89" length="14.40" shape="101.60,692.80 101.60,707.20"/>
    </edge>
    <edge id=":A4_8" function="internal">
        <lane id=":A4_8_0" index="0" speed="8.00" length="14.19" shape="101.60,692.80 101.05,696.65 99.40,699.40 96.65,701.05 92.80,701.60"/>
    </edge>
    <edge id=":A4_9" function="internal">
        <lane id=":A4_9_0" index="0" speed="6.51" length="9.03" shape="92.80,698.40 95.25,698.05 97.00,697.00 98.05,695.25 98.40,692.80"/>
    </edge>
    <edge id=":A4_10" function="internal">
        <lane id=":A4_10_0" index="0" speed="13.89" length="14.40" shape="92.80,698.40 107.20,698.40"/>
    </edge>
    <edge id=":A4_11" function="internal">
        <lane id=":A4_11_0" index="0" speed="8.00" length="4.07" shape="92.80,698.40 96.65,698.95 96.80,699.04"/>
    </edge>
    <edge id=":A4_13" function="internal">
        <lane id=":A4_13_0" index="0" speed="8.00" length="10.13" shape="96.80,699.04 99.40,700.60 101.05,703.35 101.60,707.20"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="248.40,107.20 248.05,104.75 247.00,103.00 245.25,101.95 242.80,101.60"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="14.40" shape="248.40,107.20 248.40,92.80"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="8.00" length="14.19" shape="248.40,107.20 248.95,103.35 250.60,100.60 253.35,98.95 257.20,98.40"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="6.51" length="9.03" shape="257.20,101.60 254.75,101.95 253.00,103.00 251.95,104.75 251.60,107.20"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="14.40" shape="257.20,101.60 242.80,101.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="8.00" length="14.19" shape="257.20,101.60 253.35,101.05 250.60,99.40 248.95,96.65 248.40,92.80"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="6.51" length="9.03" shape="251.60,92.80 251.95,95.25 253.00,97.00 254.75,98.05 257.20,98.40"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="13.89" length="14.40" shape="251.60,92.80 251.60,107.20"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="8.00" length="14.19" shape="251.60,92.80 251.05,96.65 249.40,99.40 246.65,101.05 242.80,101.60"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="6.51" length="9.03" shape="242.80,98.40 245.25,98.05 247.00,97.00 248.05,95.25 248.40,92.80"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="13.89" length="14.40" shape="242.80,98.40 257.20,98.40"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="8.00" length="14.19" shape="242.80,98.40 246.65,98.95 249.40,100.60 251.05,103.35 251.60,107.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="248.40,257.20 248.05,254.75 247.00,253.00 245.25,251.95 242.80,251.60"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="14.40" shape="248.40,257.20 248.40,242.80"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="8.00" length="4.07" shape="248.40,257.20 248.95,253.35 249.04,253.20"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="8.00" length="10.13" shape="249.04,253.20 250.60,250.60 253.35,248.95 257.20,248.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.51" length="9.03" shape="257.20,251.60 254.75,251.95 253.00,253.00 251.95,254.75 251.60,257.20"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="13.89" length="14.40" shape="257.20,251.60 242.80,251.60"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="8.00" length="4.07" shape="257.20,251.60 253.35,251.05 253.20,250.96"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="8.00" length="10.13" shape="253.20,250.96 250.60,249.40 248.95,246.65 248.40,242.80"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.51" length="9.03" shape="251.60,242.80 251.95,245.25 253.00,247.00 254.75,248.05 257.20,248.40"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="13.89" length="14.40" shape="251.60,242.80 251.60,257.20"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="8.00" length="4.07" shape="251.60,242.80 251.05,246.65 250.96,246.80"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="8.00" length="10.13" shape="250.96,246.80 249.40,249.40 246.65,251.05 242.80,251.60"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="6.51" length="9.03" shape="242.80,248.40 245.25,248.05 247.00,247.00 248.05,245.25 248.40,242.80"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="13.89" length="14.40" shape="242.80,248.40 257.20,248.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="8.00" length="4.07" shape="242.80,248.40 246.65,248.95 246.80,249.04"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="8.00" length="10.13" shape="246.80,249.04 249.40,250.60 251.05,253.35 251.60,257.20"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="248.40,407.20 248.05,404.75 247.00,403.00 245.25,401.95 242.80,401.60"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="14.40" shape="248.40,407.20 248.40,392.80"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="8.00" length="4.07" shape="248.40,407.20 248.95,403.35 249.04,403.20"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="8.00" length="10.13" shape="249.04,403.20 250.60,400.60 253.35,398.95 257.20,398.40"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.51" length="9.03" shape="257.20,401.60 254.75,401.95 253.00,403.00 251.95,404.75 251.60,407.20"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="13.89" length="14.40" shape="257.20,401.60 242.80,401.60"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="8.00" length="4.07" shape="257.20,401.60 253.35,401.05 253.20,400.96"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="8.00" length="10.13" shape="253.20,400.96 250.60,399.40 248.95,396.65 248.40,392.80"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.51" length="9.03" shape="251.60,392.80 251.95,395.25 253.00,397.00 254.75,398.05 257.20,398.40"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="13.89" length="14.40" shape="251.60,392.80 251.60,407.20"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="8.00" length="4.07" shape="251.60,392.80 251.05,396.65 250.96,396.80"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="8.00" length="10.13" shape="250.96,396.80 249.40,399.40 246.65,401.05 242.80,401.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="6.51" length="9.03" shape="242.80,398.40 245.25,398.05 247.00,397.00 248.05,395.25 248.40,392.80"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="13.89" length="14.40" shape="242.80,398.40 257.20,398.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="8.00" length="4.07" shape="242.80,398.40 246.65,398.95 246.80,399.04"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="8.00" length="10.13" shape="246.80,399.04 249.40,400.60 251.05,403.35 251.60,407.20"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="248.40,557.20 248.05,554.75 247.00,553.00 245.25,551.95 242.80,551.60"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="14.40" shape="248.40,557.20 248.40,542.80"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="8.00" length="4.07" shape="248.40,557.20 248.95,553.35 249.04,553.20"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="8.00" length="10.13" shape="249.04,553.20 250.60,550.60 253.35,548.95 257.20,548.40"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="6.51" length="9.03" shape="257.20,551.60 254.75,551.95 253.00,553.00 251.95,554.75 251.60,557.20"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="13.89" length="14.40" shape="257.20,551.60 242.80,551.60"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="8.00" length="4.07" shape="257.20,551.60 253.35,551.05 253.20,550.96"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="8.00" length="10.13" shape="253.20,550.96 250.60,549.40 248.95,546.65 248.40,542.80"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="6.51" length="9.03" shape="251.60,542.80 251.95,545.25 253.00,547.00 254.75,548.05 257.20,548.40"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="13.89" length="14.40" shape="251.60,542.80 251.60,557.20"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="8.00" length="4.07" shape="251.60,542.80 251.05,546.65 250.96,546.80"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="8.00" length="10.13" shape="250.96,546.80 249.40,549.40 246.65,551.05 242.80,551.60"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="6.51" length="9.03" shape="242.80,548.40 245.25,548.05 247.00,547.00 248.05,545.25 248.40,542.80"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="13.89" length="14.40" shape="242.80,548.40 257.20,548.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="8.00" length="4.07" shape="242.80,548.40 246.65,548.95 246.80,549.04"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="8.00" length="10.13" shape="246.80,549.04 249.40,550.60 251.05,553.35 251.60,557.20"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.51" length="9.03" shape="248.40,707.20 248.05,704.75 247.00,703.00 245.25,701.95 242.80,701.60"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="14.40" shape="248.40,707.20 248.40,692.80"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="8.00" length="14.19" shape="248.40,707.20 248.95,703.35 250.60,700.60 253.35,698.95 257.20,698.40"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="6.51" length="9.03" shape="257.20,701.60 254.75,701.95 253.00,703.00 251.95,704.75 251.60,707.20"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="13.89" length="14.40" shape="257.20,701.60 242.80,701.60"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="8.00" length="14.19" shape="257.20,701.60 253.35,701.05 250.60,699.40 248.95,696.65 248.40,692.80"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="6.51" length="9.03" shape="251.60,692.80 251.95,695.25 253.00,697.00 254.75,698.05 257.20,698.40"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="13.89" length="14.40" shape="251.60,692.80 251.60,707.20"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="8.00" length="14.19" shape="251.60,692.80 251.05,696.65 249.40,699.40 246.65,701.05 242.80,701.60"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="6.51" length="9.03" shape="242.80,698.40 245.25,698.05 247.00,697.00 248.05,695.25 248.40,692.80"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="13.89" length="14.40" shape="242.80,698.40 257.20,698.40"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="8.00" length="14.19" shape="242.80,698.40 246.65,698.95 249.40,700.60 251.05,703.35 251.60,707.20"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="398.40,107.20 398.05,104.75 397.00,103.00 395.25,101.95 392.80,101.60"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="14.40" shape="398.40,107.20 398.40,92.80"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="8.00" length="14.19" shape="398.40,107.20 398.95,103.35 400.60,100.60 403.35,98.95 407.20,98.40"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="6.51" length="9.03" shape="407.20,101.60 404.75,101.95 403.00,103.00 401.95,104.75 401.60,107.20"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="14.40" shape="407.20,101.60 392.80,101.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="8.00" length="14.19" shape="407.20,101.60 403.35,101.05 400.60,99.40 398.95,96.65 398.40,92.80"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="6.51" length="9.03" shape="401.60,92.80 401.95,95.25 403.00,97.00 404.75,98.05 407.20,98.40"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="13.89" length="14.40" shape="401.60,92.80 401.60,107.20"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="8.00" length="14.19" shape="401.60,92.80 401.05,96.65 399.40,99.40 396.65,101.05 392.80,101.60"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="6.51" length="9.03" shape="392.80,98.40 395.25,98.05 397.00,97.00 398.05,95.25 398.40,92.80"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="13.89" length="14.40" shape="392.80,98.40 407.20,98.40"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="8.00" length="14.19" shape="392.80,98.40 396.65,98.95 399.40,100.60 401.05,103.35 401.60,107.20"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="398.40,257.20 398.05,254.75 397.00,253.00 395.25,251.95 392.80,251.60"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="14.40" shape="398.40,257.20 398.40,242.80"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="8.00" length="4.07" shape="398.40,257.20 398.95,253.35 399.04,253.20"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="8.00" length="10.13" shape="399.04,253.20 400.60,250.60 403.35,248.95 407.20,248.40"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="6.51" length="9.03" shape="407.20,251.60 404.75,251.95 403.00,253.00 401.95,254.75 401.60,257.20"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="13.89" length="14.40" shape="407.20,251.60 392.80,251.60"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="8.00" length="4.07" shape="407.20,251.60 403.35,251.05 403.20,250.96"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="8.00" length="10.13" shape="403.20,250.96 400.60,249.40 398.95,246.65 398.40,242.80"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.51" length="9.03" shape="401.60,242.80 401.95,245.25 403.00,247.00 404.75,248.05 407.20,248.40"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="13.89" length="14.40" shape="401.60,242.80 401.60,257.20"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="8.00" length="4.07" shape="401.60,242.80 401.05,246.65 400.96,246.80"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="8.00" length="10.13" shape="400.96,246.80 399.40,249.40 396.65,251.05 392.80,251.60"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="6.51" length="9.03" shape="392.80,248.40 395.25,248.05 397.00,247.00 398.05,245.25 398.40,242.80"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="13.89" length="14.40" shape="392.80,248.40 407.20,248.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="8.00" length="4.07" shape="392.80,248.40 396.65,248.95 396.80,249.04"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="8.00" length="10.13" shape="396.80,249.04 399.40,250.60 401.05,253.35 401.60,257.20"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="398.40,407.20 398.05,404.75 397.00,403.00 395.25,401.95 392.80,401.60"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="14.40" shape="398.40,407.20 398.40,392.80"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="8.00" length="4.07" shape="398.40,407.20 398.95,403.35 399.04,403.20"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="8.00" length="10.13" shape="399.04,403.20 400.60,400.60 403.35,398.95 407.20,398.40"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="6.51" length="9.03" shape="407.20,401.60 404.75,401.95 403.00,403.00 401.95,404.75 401.60,407.20"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="13.89" length="14.40" shape="407.20,401.60 392.80,401.60"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="8.00" length="4.07" shape="407.20,401.60 403.35,401.05 403.20,400.96"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="8.00" length="10.13" shape="403.20,400.96 400.60,399.40 398.95,396.65 398.40,392.80"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="6.51" length="9.03" shape="401.60,392.80 401.95,395.25 403.00,397.00 404.75,398.05 407.20,398.40"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="13.89" length="14.40" shape="401.60,392.80 401.60,407.20"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="8.00" length="4.07" shape="401.60,392.80 401.05,396.65 400.96,396.80"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="8.00" length="10.13" shape="400.96,396.80 399.40,399.40 396.65,401.05 392.80,401.60"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="6.51" length="9.03" shape="392.80,398.40 395.25,398.05 397.00,397.00 398.05,395.25 398.40,392.80"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="13.89" length="14.40" shape="392.80,398.40 407.20,398.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="8.00" length="4.07" shape="392.80,398.40 396.65,398.95 396.80,399.04"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="8.00" length="10.13" shape="396.80,399.04 399.40,400.60 401.05,403.35 401.60,407.20"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="398.40,557.20 398.05,554.75 397.00,553.00 395.25,551.95 392.80,551.60"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="14.40" shape="398.40,557.20 398.40,542.80"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="8.00" length="4.07" shape="398.40,557.20 398.95,553.35 399.04,553.20"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="8.00" length="10.13" shape="399.04,553.20 400.60,550.60 403.35,548.95 407.20,548.40"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="6.51" length="9.03" shape="407.20,551.60 404.75,551.95 403.00,553.00 401.95,554.75 401.60,557.20"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="13.89" length="14.40" shape="407.20,551.60 392.80,551.60"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="8.00" length="4.07" shape="407.20,551.60 403.35,551.05 403.20,550.96"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="8.00" length="10.13" shape="403.20,550.96 400.60,549.40 398.95,546.65 398.40,542.80"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="6.51" length="9.03" shape="401.60,542.80 401.95,545.25 403.00,547.00 404.75,548.05 407.20,548.40"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="13.89" length="14.40" shape="401.60,542.80 401.60,557.20"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="8.00" length="4.07" shape="401.60,542.80 401.05,546.65 400.96,546.80"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="8.00" length="10.13" shape="400.96,546.80 399.40,549.40 396.65,551.05 392.80,551.60"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="6.51" length="9.03" shape="392.80,548.40 395.25,548.05 397.00,547.00 398.05,545.25 398.40,542.80"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="13.89" length="14.40" shape="392.80,548.40 407.20,548.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="8.00" length="4.07" shape="392.80,548.40 396.65,548.95 396.80,549.04"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="8.00" length="10.13" shape="396.80,549.04 399.40,550.60 401.05,553.35 401.60,557.20"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.51" length="9.03" shape="398.40,707.20 398.05,704.75 397.00,703.00 395.25,701.95 392.80,701.60"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="14.40" shape="398.40,707.20 398.40,692.80"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="8.00" length="14.19" shape="398.40,707.20 398.95,703.35 400.60,700.60 403.35,698.95 407.20,698.40"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="6.51" length="9.03" shape="407.20,701.60 404.75,701.95 403.00,703.00 401.95,704.75 401.60,707.20"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="13.89" length="14.40" shape="407.20,701.60 392.80,701.60"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="8.00" length="14.19" shape="407.20,701.60 403.35,701.05 400.60,699.40 398.95,696.65 398.40,692.80"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="6.51" length="9.03" shape="401.60,692.80 401.95,695.25 403.00,697.00 404.75,698.05 407.20,698.40"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="13.89" length="14.40" shape="401.60,692.80 401.60,707.20"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="8.00" length="14.19" shape="401.60,692.80 401.05,696.65 399.40,699.40 396.65,701.05 392.80,701.60"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="6.51" length="9.03" shape="392.80,698.40 395.25,698.05 397.00,697.00 398.05,695.25 398.40,692.80"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="13.89" length="14.40" shape="392.80,698.40 407.20,698.40"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="8.00" length="14.19" shape="392.80,698.40 396.65,698.95 399.40,700.60 401.05,703.35 401.60,707.20"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="548.40,107.20 548.05,104.75 547.00,103.00 545.25,101.95 542.80,101.60"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="13.89" length="14.40" shape="548.40,107.20 548.40,92.80"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="8.00" length="14.19" shape="548.40,107.20 548.95,103.35 550.60,100.60 553.35,98.95 557.20,98.40"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="6.51" length="9.03" shape="557.20,101.60 554.75,101.95 553.00,103.00 551.95,104.75 551.60,107.20"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="13.89" length="14.40" shape="557.20,101.60 542.80,101.60"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="8.00" length="14.19" shape="557.20,101.60 553.35,101.05 550.60,99.40 548.95,96.65 548.40,92.80"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="6.51" length="9.03" shape="551.60,92.80 551.95,95.25 553.00,97.00 554.75,98.05 557.20,98.40"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="13.89" length="14.40" shape="551.60,92.80 551.60,107.20"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="8.00" length="14.19" shape="551.60,92.80 551.05,96.65 549.40,99.40 546.65,101.05 542.80,101.60"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="6.51" length="9.03" shape="542.80,98.40 545.25,98.05 547.00,97.00 548.05,95.25 548.40,92.80"/>
    </edge>
    <edge id=":D0_10" function="internal">
        <lane id=":D0_10_0" index="0" speed="13.89" length="14.40" shape="542.80,98.40 557.20,98.40"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="8.00" length="14.19" shape="542.80,98.40 546.65,98.95 549.40,100.60 551.05,103.35 551.60,107.20"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="548.40,257.20 548.05,254.75 547.00,253.00 545.25,251.95 542.80,251.60"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="14.40" shape="548.40,257.20 548.40,242.80"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="8.00" length="4.07" shape="548.40,257.20 548.95,253.35 549.04,253.20"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="8.00" length="10.13" shape="549.04,253.20 550.60,250.60 553.35,248.95 557.20,248.40"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="6.51" length="9.03" shape="557.20,251.60 554.75,251.95 553.00,253.00 551.95,254.75 551.60,257.20"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="13.89" length="14.40" shape="557.20,251.60 542.80,251.60"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="8.00" length="4.07" shape="557.20,251.60 553.35,251.05 553.20,250.96"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="8.00" length="10.13" shape="553.20,250.96 550.60,249.40 548.95,246.65 548.40,242.80"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="6.51" length="9.03" shape="551.60,242.80 551.95,245.25 553.00,247.00 554.75,248.05 557.20,248.40"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="13.89" length="14.40" shape="551.60,242.80 551.60,257.20"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="8.00" length="4.07" shape="551.60,242.80 551.05,246.65 550.96,246.80"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="8.00" length="10.13" shape="550.96,246.80 549.40,249.40 546.65,251.05 542.80,251.60"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="6.51" length="9.03" shape="542.80,248.40 545.25,248.05 547.00,247.00 548.05,245.25 548.40,242.80"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="13.89" length="14.40" shape="542.80,248.40 557.20,248.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="8.00" length="4.07" shape="542.80,248.40 546.65,248.95 546.80,249.04"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="8.00" length="10.13" shape="546.80,249.04 549.40,250.60 551.05,253.35 551.60,257.20"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="548.40,407.20 548.05,404.75 547.00,403.00 545.25,401.95 542.80,401.60"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="14.40" shape="548.40,407.20 548.40,392.80"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="8.00" length="4.07" shape="548.40,407.20 548.95,403.35 549.04,403.20"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="8.00" length="10.13" shape="549.04,403.20 550.60,400.60 553.35,398.95 557.20,398.40"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="6.51" length="9.03" shape="557.20,401.60 554.75,401.95 553.00,403.00 551.95,404.75 551.60,407.20"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="13.89" length="14.40" shape="557.20,401.60 542.80,401.60"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="8.00" length="4.07" shape="557.20,401.60 553.35,401.05 553.20,400.96"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="8.00" length="10.13" shape="553.20,400.96 550.60,399.40 548.95,396.65 548.40,392.80"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="6.51" length="9.03" shape="551.60,392.80 551.95,395.25 553.00,397.00 554.75,398.05 557.20,398.40"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="13.89" length="14.40" shape="551.60,392.80 551.60,407.20"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="8.00" length="4.07" shape="551.60,392.80 551.05,396.65 550.96,396.80"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" speed="8.00" length="10.13" shape="550.96,396.80 549.40,399.40 546.65,401.05 542.80,401.60"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="6.51" length="9.03" shape="542.80,398.40 545.25,398.05 547.00,397.00 548.05,395.25 548.40,392.80"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="13.89" length="14.40" shape="542.80,398.40 557.20,398.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="8.00" length="4.07" shape="542.80,398.40 546.65,398.95 546.80,399.04"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="8.00" length="10.13" shape="546.80,399.04 549.40,400.60 551.05,403.35 551.60,407.20"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="548.40,557.20 548.05,554.75 547.00,553.00 545.25,551.95 542.80,551.60"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="14.40" shape="548.40,557.20 548.40,542.80"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="8.00" length="4.07" shape="548.40,557.20 548.95,553.35 549.04,553.20"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="8.00" length="10.13" shape="549.04,553.20 550.60,550.60 553.35,548.95 557.20,548.40"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="6.51" length="9.03" shape="557.20,551.60 554.75,551.95 553.00,553.00 551.95,554.75 551.60,557.20"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="13.89" length="14.40" shape="557.20,551.60 542.80,551.60"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="8.00" length="4.07" shape="557.20,551.60 553.35,551.05 553.20,550.96"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="8.00" length="10.13" shape="553.20,550.96 550.60,549.40 548.95,546.65 548.40,542.80"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="6.51" length="9.03" shape="551.60,542.80 551.95,545.25 553.00,547.00 554.75,548.05 557.20,548.40"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="13.89" length="14.40" shape="551.60,542.80 551.60,557.20"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="8.00" length="4.07" shape="551.60,542.80 551.05,546.65 550.96,546.80"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" speed="8.00" length="10.13" shape="550.96,546.80 549.40,549.40 546.65,551.05 542.80,551.60"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="6.51" length="9.03" shape="542.80,548.40 545.25,548.05 547.00,547.00 548.05,545.25 548.40,542.80"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="13.89" length="14.40" shape="542.80,548.40 557.20,548.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="8.00" length="4.07" shape="542.80,548.40 546.65,548.95 546.80,549.04"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="8.00" length="10.13" shape="546.80,549.04 549.40,550.60 551.05,553.35 551.60,557.20"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.51" length="9.03" shape="548.40,707.20 548.05,704.75 547.00,703.00 545.25,701.95 542.80,701.60"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="14.40" shape="548.40,707.20 548.40,692.80"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="8.00" length="14.19" shape="548.40,707.20 548.95,703.35 550.60,700.60 553.35,698.95 557.20,698.40"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="6.51" length="9.03" shape="557.20,701.60 554.75,701.95 553.00,703.00 551.95,704.75 551.60,707.20"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="13.89" length="14.40" shape="557.20,701.60 542.80,701.60"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="8.00" length="14.19" shape="557.20,701.60 553.35,701.05 550.60,699.40 548.95,696.65 548.40,692.80"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="6.51" length="9.03" shape="551.60,692.80 551.95,695.25 553.00,697.00 554.75,698.05 557.20,698.40"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="13.89" length="14.40" shape="551.60,692.80 551.60,707.20"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="8.00" length="14.19" shape="551.60,692.80 551.05,696.65 549.40,699.40 546.65,701.05 542.80,701.60"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="6.51" length="9.03" shape="542.80,698.40 545.25,698.05 547.00,697.00 548.05,695.25 548.40,692.80"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" speed="13.89" length="14.40" shape="542.80,698.40 557.20,698.40"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="8.00" length="14.19" shape="542.80,698.40 546.65,698.95 549.40,700.60 551.05,703.35 551.60,707.20"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" shape="698.40,107.20 698.05,104.75 697.00,103.00 695.25,101.95 692.80,101.60"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="13.89" length="14.40" shape="698.40,107.20 698.40,92.80"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" speed="8.00" length="14.19" shape="698.40,107.20 698.95,103.35 700.60,100.60 703.35,98.95 707.20,98.40"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="6.51" length="9.03" shape="707.20,101.60 704.75,101.95 703.00,103.00 701.95,104.75 701.60,107.20"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="13.89" length="14.40" shape="707.20,101.60 692.80,101.60"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="8.00" length="4.07" shape="707.20,101.60 703.35,101.05 703.20,100.96"/>
    </edge>
    <edge id=":E0_12" function="internal">
        <lane id=":E0_12_0" index="0" speed="8.00" length="10.13" shape="703.20,100.96 700.60,99.40 698.95,96.65 698.40,92.80"/>
    </edge>
    <edge id=":E0_6" function="internal">
        <lane id=":E0_6_0" index="0" speed="6.51" length="9.03" shape="701.60,92.80 701.95,95.25 703.00,97.00 704.75,98.05 707.20,98.40"/>
    </edge>
    <edge id=":E0_7" function="internal">
        <lane id=":E0_7_0" index="0" speed="13.89" length="14.40" shape="701.60,92.80 701.60,107.20"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="8.00" length="14.19" shape="701.60,92.80 701.05,96.65 699.40,99.40 696.65,101.05 692.80,101.60"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" speed="6.51" length="9.03" shape="692.80,98.40 695.25,98.05 697.00,97.00 698.05,95.25 698.40,92.80"/>
    </edge>
    <edge id=":E0_10" function="internal">
        <lane id=":E0_10_0" index="0" speed="13.89" length="14.40" shape="692.80,98.40 707.20,98.40"/>
    </edge>
    <edge id=":E0_11" function="internal">
        <lane id=":E0_11_0" index="0" speed="8.00" length="4.07" shape="692.80,98.40 696.65,98.95 696.80,99.04"/>
    </edge>
    <edge id=":E0_13" function="internal">
        <lane id=":E0_13_0" index="0" speed="8.00" length="10.13" shape="696.80,99.04 699.40,100.60 701.05,103.35 701.60,107.20"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" shape="698.40,257.20 698.05,254.75 697.00,253.00 695.25,251.95 692.80,251.60"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="14.40" shape="698.40,257.20 698.40,242.80"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" speed="8.00" length="14.19" shape="698.40,257.20 698.95,253.35 700.60,250.60 703.35,248.95 707.20,248.40"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="6.51" length="9.03" shape="707.20,251.60 704.75,251.95 703.00,253.00 701.95,254.75 701.60,257.20"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="13.89" length="14.40" shape="707.20,251.60 692.80,251.60"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="8.00" length="4.07" shape="707.20,251.60 703.35,251.05 703.20,250.96"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="8.00" length="10.13" shape="703.20,250.96 700.60,249.40 698.95,246.65 698.40,242.80"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="6.51" length="9.03" shape="701.60,242.80 701.95,245.25 703.00,247.00 704.75,248.05 707.20,248.40"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="13.89" length="14.40" shape="701.60,242.80 701.60,257.20"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="8.00" length="14.19" shape="701.60,242.80 701.05,246.65 699.40,249.40 696.65,251.05 692.80,251.60"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="6.51" length="9.03" shape="692.80,248.40 695.25,248.05 697.00,247.00 698.05,245.25 698.40,242.80"/>
    </edge>
    <edge id=":E1_10" function="internal">
        <lane id=":E1_10_0" index="0" speed="13.89" length="14.40" shape="692.80,248.40 707.20,248.40"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="8.00" length="4.07" shape="692.80,248.40 696.65,248.95 696.80,249.04"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="8.00" length="10.13" shape="696.80,249.04 699.40,250.60 701.05,253.35 701.60,257.20"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" shape="698.40,407.20 698.05,404.75 697.00,403.00 695.25,401.95 692.80,401.60"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="14.40" shape="698.40,407.20 698.40,392.80"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" speed="8.00" length="14.19" shape="698.40,407.20 698.95,403.35 700.60,400.60 703.35,398.95 707.20,398.40"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="6.51" length="9.03" shape="707.20,401.60 704.75,401.95 703.00,403.00 701.95,404.75 701.60,407.20"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="13.89" length="14.40" shape="707.20,401.60 692.80,401.60"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="8.00" length="4.07" shape="707.20,401.60 703.35,401.05 703.20,400.96"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="8.00" length="10.13" shape="703.20,400.96 700.60,399.40 698.95,396.65 698.40,392.80"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="6.51" length="9.03" shape="701.60,392.80 701.95,395.25 703.00,397.00 704.75,398.05 707.20,398.40"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="13.89" length="14.40" shape="701.60,392.80 701.60,407.20"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="8.00" length="14.19" shape="701.60,392.80 701.05,396.65 699.40,399.40 696.65,401.05 692.80,401.60"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="6.51" length="9.03" shape="692.80,398.40 695.25,398.05 697.00,397.00 698.05,395.25 698.40,392.80"/>
    </edge>
    <edge id=":E2_10" function="internal">
        <lane id=":E2_10_0" index="0" speed="13.89" length="14.40" shape="692.80,398.40 707.20,398.40"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="8.00" length="4.07" shape="692.80,398.40 696.65,398.95 696.80,399.04"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="8.00" length="10.13" shape="696.80,399.04 699.40,400.60 701.05,403.35 701.60,407.20"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" shape="698.40,557.20 698.05,554.75 697.00,553.00 695.25,551.95 692.80,551.60"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="14.40" shape="698.40,557.20 698.40,542.80"/>
    </edge>
    <edge id=":E3_2" function="internal">
        <lane id=":E3_2_0" index="0" speed="8.00" length="14.19" shape="698.40,557.20 698.95,553.35 700.60,550.60 703.35,548.95 707.20,548.40"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="6.51" length="9.03" shape="707.20,551.60 704.75,551.95 703.00,553.00 701.95,554.75 701.60,557.20"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="13.89" length="14.40" shape="707.20,551.60 692.80,551.60"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="8.00" length="4.07" shape="707.20,551.60 703.35,551.05 703.20,550.96"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" speed="8.00" length="10.13" shape="703.20,550.96 700.60,549.40 698.95,546.65 698.40,542.80"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="6.51" length="9.03" shape="701.60,542.80 701.95,545.25 703.00,547.00 704.75,548.05 707.20,548.40"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" speed="13.89" length="14.40" shape="701.60,542.80 701.60,557.20"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="8.00" length="14.19" shape="701.60,542.80 701.05,546.65 699.40,549.40 696.65,551.05 692.80,551.60"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="6.51" length="9.03" shape="692.80,548.40 695.25,548.05 697.00,547.00 698.05,545.25 698.40,542.80"/>
    </edge>
    <edge id=":E3_10" function="internal">
        <lane id=":E3_10_0" index="0" speed="13.89" length="14.40" shape="692.80,548.40 707.20,548.40"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="8.00" length="4.07" shape="692.80,548.40 696.65,548.95 696.80,549.04"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="8.00" length="10.13" shape="696.80,549.04 699.40,550.60 701.05,553.35 701.60,557.20"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.51" length="9.03" shape="698.40,707.20 698.05,704.75 697.00,703.00 695.25,701.95 692.80,701.60"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.89" length="14.40" shape="698.40,707.20 698.40,692.80"/>
    </edge>
    <edge id=":E4_2" function="internal">
        <lane id=":E4_2_0" index="0" speed="8.00" length="14.19" shape="698.40,707.20 698.95,703.35 700.60,700.60 703.35,698.95 707.20,698.40"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="6.51" length="9.03" shape="707.20,701.60 704.75,701.95 703.00,703.00 701.95,704.75 701.60,707.20"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="13.89" length="14.40" shape="707.20,701.60 692.80,701.60"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="8.00" length="4.07" shape="707.20,701.60 703.35,701.05 703.20,700.96"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" speed="8.00" length="10.13" shape="703.20,700.96 700.60,699.40 698.95,696.65 698.40,692.80"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" speed="6.51" length="9.03" shape="701.60,692.80 701.95,695.25 703.00,697.00 704.75,698.05 707.20,698.40"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="13.89" length="14.40" shape="701.60,692.80 701.60,707.20"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="8.00" length="14.19" shape="701.60,692.80 701.05,696.65 699.40,699.40 696.65,701.05 692.80,701.60"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="6.51" length="9.03" shape="692.80,698.40 695.25,698.05 697.00,697.00 698.05,695.25 698.40,692.80"/>
    </edge>
    <edge id=":E4_10" function="internal">
        <lane id=":E4_10_0" index="0" speed="13.89" length="14.40" shape="692.80,698.40 707.20,698.40"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="8.00" length="4.07" shape="692.80,698.40 696.65,698.95 696.80,699.04"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="8.00" length="10.13" shape="696.80,699.04 699.40,700.60 701.05,703.35 701.60,707.20"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="2">
        <lane id="A0A1_0" index="0" speed="13.89" length="135.60" shape="101.60,107.20 101.60,242.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="3">
        <lane id="A0B0_0" index="0" speed="13.89" length="135.60" shape="107.20,98.40 242.80,98.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="2">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="92.80" shape="98.40,92.80 98.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="3">
        <lane id="A0left0_0" index="0" speed="13.89" length="92.80" shape="92.80,101.60 0.00,101.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="2">
        <lane id="A1A0_0" index="0" speed="13.89" length="135.60" shape="98.40,242.80 98.40,107.20"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="2">
        <lane id="A1A2_0" index="0" speed="13.89" length="135.60" shape="101.60,257.20 101.60,392.80"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="3">
        <lane id="A1B1_0" index="0" speed="13.89" length="135.60" shape="107.20,248.40 242.80,248.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="3">
        <lane id="A1left1_0" index="0" speed="13.89" length="92.80" shape="92.80,251.60 0.00,251.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="2">
        <lane id="A2A1_0" index="0" speed="13.89" length="135.60" shape="98.40,392.80 98.40,257.20"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="2">
        <lane id="A2A3_0" index="0" speed="13.89" length="135.60" shape="101.60,407.20 101.60,542.80"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="3">
        <lane id="A2B2_0" index="0" speed="13.89" length="135.60" shape="107.20,398.40 242.80,398.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="3">
        <lane id="A2left2_0" index="0" speed="13.89" length="92.80" shape="92.80,401.60 0.00,401.60"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="2">
        <lane id="A3A2_0" index="0" speed="13.89" length="135.60" shape="98.40,542.80 98.40,407.20"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="2">
        <lane id="A3A4_0" index="0" speed="13.89" length="135.60" shape="101.60,557.20 101.60,692.80"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="3">
        <lane id="A3B3_0" index="0" speed="13.89" length="135.60" shape="107.20,548.40 242.80,548.40"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="3">
        <lane id="A3left3_0" index="0" speed="13.89" length="92.80" shape="92.80,551.60 0.00,551.60"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="2">
        <lane id="A4A3_0" index="0" speed="13.89" length="135.60" shape="98.40,692.80 98.40,557.20"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="3">
        <lane id="A4B4_0" index="0" speed="13.89" length="135.60" shape="107.20,698.40 242.80,698.40"/>
    </edge>
    <edge id="A4left4" from="A4" to="left4" priority="3">
        <lane id="A4left4_0" index="0" speed="13.89" length="92.80" shape="92.80,701.60 0.00,701.60"/>
    </edge>
    <edge id="A4top0" from="A4" to="top0" priority="2">
        <lane id="A4top0_0" index="0" speed="13.89" length="92.80" shape="101.60,707.20 101.60,800.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="3">
        <lane id="B0A0_0" index="0" speed="13.89" length="135.60" shape="242.80,101.60 107.20,101.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="2">
        <lane id="B0B1_0" index="0" speed="13.89" length="135.60" shape="251.60,107.20 251.60,242.80"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="3">
        <lane id="B0C0_0" index="0" speed="13.89" length="135.60" shape="257.20,98.40 392.80,98.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="2">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="92.80" shape="248.40,92.80 248.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="3">
        <lane id="B1A1_0" index="0" speed="13.89" length="135.60" shape="242.80,251.60 107.20,251.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="2">
        <lane id="B1B0_0" index="0" speed="13.89" length="135.60" shape="248.40,242.80 248.40,107.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="2">
        <lane id="B1B2_0" index="0" speed="13.89" length="135.60" shape="251.60,257.20 251.60,392.80"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="3">
        <lane id="B1C1_0" index="0" speed="13.89" length="135.60" shape="257.20,248.40 392.80,248.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="3">
        <lane id="B2A2_0" index="0" speed="13.89" length="135.60" shape="242.80,401.60 107.20,401.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="2">
        <lane id="B2B1_0" index="0" speed="13.89" length="135.60" shape="248.40,392.80 248.40,257.20"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="2">
        <lane id="B2B3_0" index="0" speed="13.89" length="135.60" shape="251.60,407.20 251.60,542.80"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="3">
        <lane id="B2C2_0" index="0" speed="13.89" length="135.60" shape="257.20,398.40 392.80,398.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="3">
        <lane id="B3A3_0" index="0" speed="13.89" length="135.60" shape="242.80,551.60 107.20,551.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="2">
        <lane id="B3B2_0" index="0" speed="13.89" length="135.60" shape="248.40,542.80 248.40,407.20"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="2">
        <lane id="B3B4_0" index="0" speed="13.89" length="135.60" shape="251.60,557.20 251.60,692.80"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="3">
        <lane id="B3C3_0" index="0" speed="13.89" length="135.60" shape="257.20,548.40 392.80,548.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="3">
        <lane id="B4A4_0" index="0" speed="13.89" length="135.60" shape="242.80,701.60 107.20,701.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="2">
        <lane id="B4B3_0" index="0" speed="13.89" length="135.60" shape="248.40,692.80 248.40,557.20"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="3">
        <lane id="B4C4_0" index="0" speed="13.89" length="135.60" shape="257.20,698.40 392.80,698.40"/>
    </edge>
    <edge id="B4top1" from="B4" to="top1" priority="2">
        <lane id="B4top1_0" index="0" speed="13.89" length="92.80" shape="251.60,707.20 251.60,800.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="3">
        <lane id="C0B0_0" index="0" speed="13.89" length="135.60" shape="392.80,101.60 257.20,101.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="2">
        <lane id="C0C1_0" index="0" speed="13.89" length="135.60" shape="401.60,107.20 401.60,242.80"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="3">
        <lane id="C0D0_0" index="0" speed="13.89" length="135.60" shape="407.20,98.40 542.80,98.40"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="2">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="92.80" shape="398.40,92.80 398.40,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="3">
        <lane id="C1B1_0" index="0" speed="13.89" length="135.60" shape="392.80,251.60 257.20,251.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="2">
        <lane id="C1C0_0" index="0" speed="13.89" length="135.60" shape="398.40,242.80 398.40,107.20"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="2">
        <lane id="C1C2_0" index="0" speed="13.89" length="135.60" shape="401.60,257.20 401.60,392.80"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="3">
        <lane id="C1D1_0" index="0" speed="13.89" length="135.60" shape="407.20,248.40 542.80,248.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="3">
        <lane id="C2B2_0" index="0" speed="13.89" length="135.60" shape="392.80,401.60 257.20,401.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="2">
        <lane id="C2C1_0" index="0" speed="13.89" length="135.60" shape="398.40,392.80 398.40,257.20"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="2">
        <lane id="C2C3_0" index="0" speed="13.89" length="135.60" shape="401.60,407.20 401.60,542.80"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="3">
        <lane id="C2D2_0" index="0" speed="13.89" length="135.60" shape="407.20,398.40 542.80,398.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="3">
        <lane id="C3B3_0" index="0" speed="13.89" length="135.60" shape="392.80,551.60 257.20,551.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="2">
        <lane id="C3C2_0" index="0" speed="13.89" length="135.60" shape="398.40,542.80 398.40,407.20"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="2">
        <lane id="C3C4_0" index="0" speed="13.89" length="135.60" shape="401.60,557.20 401.60,692.80"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="3">
        <lane id="C3D3_0" index="0" speed="13.89" length="135.60" shape="407.20,548.40 542.80,548.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="3">
        <lane id="C4B4_0" index="0" speed="13.89" length="135.60" shape="392.80,701.60 257.20,701.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="2">
        <lane id="C4C3_0" index="0" speed="13.89" length="135.60" shape="398.40,692.80 398.40,557.20"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="3">
        <lane id="C4D4_0" index="0" speed="13.89" length="135.60" shape="407.20,698.40 542.80,698.40"/>
    </edge>
    <edge id="C4top2" from="C4" to="top2" priority="2">
        <lane id="C4top2_0" index="0" speed="13.89" length="92.80" shape="401.60,707.20 401.60,800.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="3">
        <lane id="D0C0_0" index="0" speed="13.89" length="135.60" shape="542.80,101.60 407.20,101.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="2">
        <lane id="D0D1_0" index="0" speed="13.89" length="135.60" shape="551.60,107.20 551.60,242.80"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="3">
        <lane id="D0E0_0" index="0" speed="13.89" length="135.60" shape="557.20,98.40 692.80,98.40"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="2">
        <lane id="D0bottom3_0" index="0" speed="13.89" length="92.80" shape="548.40,92.80 548.40,0.00"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="3">
        <lane id="D1C1_0" index="0" speed="13.89" length="135.60" shape="542.80,251.60 407.20,251.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="2">
        <lane id="D1D0_0" index="0" speed="13.89" length="135.60" shape="548.40,242.80 548.40,107.20"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="2">
        <lane id="D1D2_0" index="0" speed="13.89" length="135.60" shape="551.60,257.20 551.60,392.80"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="3">
        <lane id="D1E1_0" index="0" speed="13.89" length="135.60" shape="557.20,248.40 692.80,248.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="3">
        <lane id="D2C2_0" index="0" speed="13.89" length="135.60" shape="542.80,401.60 407.20,401.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="2">
        <lane id="D2D1_0" index="0" speed="13.89" length="135.60" shape="548.40,392.80 548.40,257.20"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="2">
        <lane id="D2D3_0" index="0" speed="13.89" length="135.60" shape="551.60,407.20 551.60,542.80"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="3">
        <lane id="D2E2_0" index="0" speed="13.89" length="135.60" shape="557.20,398.40 692.80,398.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="3">
        <lane id="D3C3_0" index="0" speed="13.89" length="135.60" shape="542.80,551.60 407.20,551.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="2">
        <lane id="D3D2_0" index="0" speed="13.89" length="135.60" shape="548.40,542.80 548.40,407.20"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="2">
        <lane id="D3D4_0" index="0" speed="13.89" length="135.60" shape="551.60,557.20 551.60,692.80"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="3">
        <lane id="D3E3_0" index="0" speed="13.89" length="135.60" shape="557.20,548.40 692.80,548.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="3">
        <lane id="D4C4_0" index="0" speed="13.89" length="135.60" shape="542.80,701.60 407.20,701.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="2">
        <lane id="D4D3_0" index="0" speed="13.89" length="135.60" shape="548.40,692.80 548.40,557.20"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="3">
        <lane id="D4E4_0" index="0" speed="13.89" length="135.60" shape="557.20,698.40 692.80,698.40"/>
    </edge>
    <edge id="D4top3" from="D4" to="top3" priority="2">
        <lane id="D4top3_0" index="0" speed="13.89" length="92.80" shape="551.60,707.20 551.60,800.00"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="3">
        <lane id="E0D0_0" index="0" speed="13.89" length="135.60" shape="692.80,101.60 557.20,101.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="2">
        <lane id="E0E1_0" index="0" speed="13.89" length="135.60" shape="701.60,107.20 701.60,242.80"/>
    </edge>
    <edge id="E0bottom4" from="E0" to="bottom4" priority="2">
        <lane id="E0bottom4_0" index="0" speed="13.89" length="92.80" shape="698.40,92.80 698.40,0.00"/>
    </edge>
    <edge id="E0right0" from="E0" to="right0" priority="3">
        <lane id="E0right0_0" index="0" speed="13.89" length="92.80" shape="707.20,98.40 800.00,98.40"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="3">
        <lane id="E1D1_0" index="0" speed="13.89" length="135.60" shape="692.80,251.60 557.20,251.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="2">
        <lane id="E1E0_0" index="0" speed="13.89" length="135.60" shape="698.40,242.80 698.40,107.20"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="2">
        <lane id="E1E2_0" index="0" speed="13.89" length="135.60" shape="701.60,257.20 701.60,392.80"/>
    </edge>
    <edge id="E1right1" from="E1" to="right1" priority="3">
        <lane id="E1right1_0" index="0" speed="13.89" length="92.80" shape="707.20,248.40 800.00,248.40"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="3">
        <lane id="E2D2_0" index="0" speed="13.89" length="135.60" shape="692.80,401.60 557.20,401.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="2">
        <lane id="E2E1_0" index="0" speed="13.89" length="135.60" shape="698.40,392.80 698.40,257.20"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="2">
        <lane id="E2E3_0" index="0" speed="13.89" length="135.60" shape="701.60,407.20 701.60,542.80"/>
    </edge>
    <edge id="E2right2" from="E2" to="right2" priority="3">
        <lane id="E2right2_0" index="0" speed="13.89" length="92.80" shape="707.20,398.40 800.00,398.40"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="3">
        <lane id="E3D3_0" index="0" speed="13.89" length="135.60" shape="692.80,551.60 557.20,551.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="2">
        <lane id="E3E2_0" index="0" speed="13.89" length="135.60" shape="698.40,542.80 698.40,407.20"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="2">
        <lane id="E3E4_0" index="0" speed="13.89" length="135.60" shape="701.60,557.20 701.60,692.80"/>
    </edge>
    <edge id="E3right3" from="E3" to="right3" priority="3">
        <lane id="E3right3_0" index="0" speed="13.89" length="92.80" shape="707.20,548.40 800.00,548.40"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="3">
        <lane id="E4D4_0" index="0" speed="13.89" length="135.60" shape="692.80,701.60 557.20,701.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="2">
        <lane id="E4E3_0" index="0" speed="13.89" length="135.60" shape="698.40,692.80 698.40,557.20"/>
    </edge>
    <edge id="E4right4" from="E4" to="right4" priority="3">
        <lane id="E4right4_0" index="0" speed="13.89" length="92.80" shape="707.20,698.40 800.00,698.40"/>
    </edge>
    <edge id="E4top4" from="E4" to="top4" priority="2">
        <lane id="E4top4_0" index="0" speed="13.89" length="92.80" shape="701.60,707.20 701.60,800.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="2">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="92.80" shape="101.60,0.00 101.60,92.80"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="2">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="92.80" shape="251.60,0.00 251.60,92.80"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="2">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="92.80" shape="401.60,0.00 401.60,92.80"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="D0" priority="2">
        <lane id="bottom3D0_0" index="0" speed="13.89" length="92.80" shape="551.60,0.00 551.60,92.80"/>
    </edge>
    <edge id="bottom4E0" from="bottom4" to="E0" priority="2">
        <lane id="bottom4E0_0" index="0" speed="13.89" length="92.80" shape="701.60,0.00 701.60,92.80"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="3">
        <lane id="left0A0_0" index="0" speed="13.89" length="92.80" shape="0.00,98.40 92.80,98.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="3">
        <lane id="left1A1_0" index="0" speed="13.89" length="92.80" shape="0.00,248.40 92.80,248.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="3">
        <lane id="left2A2_0" index="0" speed="13.89" length="92.80" shape="0.00,398.40 92.80,398.40"/>
    </edge>
    <edge id="left3A3" from="left3" to="A3" priority="3">
        <lane id="left3A3_0" index="0" speed="13.89" length="92.80" shape="0.00,548.40 92.80,548.40"/>
    </edge>
    <edge id="left4A4" from="left4" to="A4" priority="3">
        <lane id="left4A4_0" index="0" speed="13.89" length="92.80" shape="0.00,698.40 92.80,698.40"/>
    </edge>
    <edge id="right0E0" from="right0" to="E0" priority="3">
        <lane id="right0E0_0" index="0" speed="13.89" length="92.80" shape="800.00,101.60 707.20,101.60"/>
    </edge>
    <edge id="right1E1" from="right1" to="E1" priority="3">
        <lane id="right1E1_0" index="0" speed="13.89" length="92.80" shape="800.00,251.60 707.20,251.60"/>
    </edge>
    <edge id="right2E2" from="right2" to="E2" priority="3">
        <lane id="right2E2_0" index="0" speed="13.89" length="92.80" shape="800.00,401.60 707.20,401.60"/>
    </edge>
    <edge id="right3E3" from="right3" to="E3" priority="3">
        <lane id="right3E3_0" index="0" speed="13.89" length="92.80" shape="800.00,551.60 707.20,551.60"/>
    </edge>
    <edge id="right4E4" from="right4" to="E4" priority="3">
        <lane id="right4E4_0" index="0" speed="13.89" length="92.80" shape="800.00,701.60 707.20,701.60"/>
    </edge>
    <edge id="top0A4" from="top0" to="A4" priority="2">
        <lane id="top0A4_0" index="0" speed="13.89" length="92.80" shape="98.40,800.00 98.40,707.20"/>
    </edge>
    <edge id="top1B4" from="top1" to="B4" priority="2">
        <lane id="top1B4_0" index="0" speed="13.89" length="92.80" shape="248.40,800.00 248.40,707.20"/>
    </edge>
    <edge id="top2C4" from="top2" to="C4" priority="2">
        <lane id="top2C4_0" index="0" speed="13.89" length="92.80" shape="398.40,800.00 398.40,707.20"/>
    </edge>
    <edge id="top3D4" from="top3" to="D4" priority="2">
        <lane id="top3D4_0" index="0" speed="13.89" length="92.80" shape="548.40,800.00 548.40,707.20"/>
    </edge>
    <edge id="top4E4" from="top4" to="E4" priority="2">
        <lane id="top4E4_0" index="0" speed="13.89" length="92.80" shape="698.40,800.00 698.40,707.20"/>
    </edge>

    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>

    <junction id="A0" type="priority" x="100.00" y="100.00" incLanes="A1A0_0 B0A0_0 bottom0A0_0 left0A0_0" intLanes=":A0_0_0 :A0_1_0 :A0_2_0 :A0_3_0 :A0_4_0 :A0_12_0 :A0_6_0 :A0_7_0 :A0_8_0 :A0_9_0 :A0_10_0 :A0_13_0" shape="96.80,107.20 103.20,107.20 103.64,104.98 104.20,104.20 104.98,103.64 105.98,103.31 107.20,103.20 107.20,96.80 104.98,96.36 104.20,95.80 103.64,95.02 103.31,94.02 103.20,92.80 96.80,92.80 96.36,95.02 95.80,95.80 95.02,96.36 94.02,96.69 92.80,96.80 92.80,103.20 95.02,103.64 95.80,104.20 96.36,104.98 96.69,105.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="A1" type="priority" x="100.00" y="250.00" incLanes="A2A1_0 B1A1_0 A0A1_0 left1A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_12_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_13_0" shape="96.80,257.20 103.20,257.20 103.64,254.98 104.20,254.20 104.98,253.64 105.98,253.31 107.20,253.20 107.20,246.80 104.98,246.36 104.20,245.80 103.64,245.02 103.31,244.02 103.20,242.80 96.80,242.80 96.36,245.02 95.80,245.80 95.02,246.36 94.02,246.69 92.80,246.80 92.80,253.20 95.02,253.64 95.80,254.20 96.36,254.98 96.69,255.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="A2" type="priority" x="100.00" y="400.00" incLanes="A3A2_0 B2A2_0 A1A2_0 left2A2_0" intLanes=":A2_0_0 :A2_1_0 :A2_2_0 :A2_3_0 :A2_4_0 :A2_12_0 :A2_6_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_10_0 :A2_13_0" shape="96.80,407.20 103.20,407.20 103.64,404.98 104.20,404.20 104.98,403.64 105.98,403.31 107.20,403.20 107.20,396.80 104.98,396.36 104.20,395.80 103.64,395.02 103.31,394.02 103.20,392.80 96.80,392.80 96.36,395.02 95.80,395.80 95.02,396.36 94.02,396.69 92.80,396.80 92.80,403.20 95.02,403.64 95.80,404.20 96.36,404.98 96.69,405.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="A3" type="priority" x="100.00" y="550.00" incLanes="A4A3_0 B3A3_0 A2A3_0 left3A3_0" intLanes=":A3_0_0 :A3_1_0 :A3_2_0 :A3_3_0 :A3_4_0 :A3_12_0 :A3_6_0 :A3_7_0 :A3_8_0 :A3_9_0 :A3_10_0 :A3_13_0" shape="96.80,557.20 103.20,557.20 103.64,554.98 104.20,554.20 104.98,553.64 105.98,553.31 107.20,553.20 107.20,546.80 104.98,546.36 104.20,545.80 103.64,545.02 103.31,544.02 103.20,542.80 96.80,542.80 96.36,545.02 95.80,545.80 95.02,546.36 94.02,546.69 92.80,546.80 92.80,553.20 95.02,553.64 95.80,554.20 96.36,554.98 96.69,555.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="A4" type="priority" x="100.00" y="700.00" incLanes="top0A4_0 B4A4_0 A3A4_0 left4A4_0" intLanes=":A4_0_0 :A4_1_0 :A4_2_0 :A4_3_0 :A4_4_0 :A4_12_0 :A4_6_0 :A4_7_0 :A4_8_0 :A4_9_0 :A4_10_0 :A4_13_0" shape="96.80,707.20 103.20,707.20 103.64,704.98 104.20,704.20 104.98,703.64 105.98,703.31 107.20,703.20 107.20,696.80 104.98,696.36 104.20,695.80 103.64,695.02 103.31,694.02 103.20,692.80 96.80,692.80 96.36,695.02 95.80,695.80 95.02,696.36 94.02,696.69 92.80,696.80 92.80,703.20 95.02,703.64 95.80,704.20 96.36,704.98 96.69,705.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B0" type="right_before_left" x="250.00" y="100.00" incLanes="B1B0_0 C0B0_0 bottom1B0_0 A0B0_0" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_5_0 :B0_6_0 :B0_7_0 :B0_8_0 :B0_9_0 :B0_10_0 :B0_11_0" shape="246.80,107.20 253.20,107.20 253.64,104.98 254.20,104.20 254.98,103.64 255.98,103.31 257.20,103.20 257.20,96.80 254.98,96.36 254.20,95.80 253.64,95.02 253.31,94.02 253.20,92.80 246.80,92.80 246.36,95.02 245.80,95.80 245.02,96.36 244.02,96.69 242.80,96.80 242.80,103.20 245.02,103.64 245.80,104.20 246.36,104.98 246.69,105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="250.00" y="250.00" incLanes="B2B1_0 C1B1_0 B0B1_0 A1B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_12_0 :B1_3_0 :B1_4_0 :B1_13_0 :B1_6_0 :B1_7_0 :B1_14_0 :B1_9_0 :B1_10_0 :B1_15_0" shape="246.80,257.20 253.20,257.20 253.64,254.98 254.20,254.20 254.98,253.64 255.98,253.31 257.20,253.20 257.20,246.80 254.98,246.36 254.20,245.80 253.64,245.02 253.31,244.02 253.20,242.80 246.80,242.80 246.36,245.02 245.80,245.80 245.02,246.36 244.02,246.69 242.80,246.80 242.80,253.20 245.02,253.64 245.80,254.20 246.36,254.98 246.69,255.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="250.00" y="400.00" incLanes="B3B2_0 C2B2_0 B1B2_0 A2B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_12_0 :B2_3_0 :B2_4_0 :B2_13_0 :B2_6_0 :B2_7_0 :B2_14_0 :B2_9_0 :B2_10_0 :B2_15_0" shape="246.80,407.20 253.20,407.20 253.64,404.98 254.20,404.20 254.98,403.64 255.98,403.31 257.20,403.20 257.20,396.80 254.98,396.36 254.20,395.80 253.64,395.02 253.31,394.02 253.20,392.80 246.80,392.80 246.36,395.02 245.80,395.80 245.02,396.36 244.02,396.69 242.80,396.80 242.80,403.20 245.02,403.64 245.80,404.20 246.36,404.98 246.69,405.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="250.00" y="550.00" incLanes="B4B3_0 C3B3_0 B2B3_0 A3B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_12_0 :B3_3_0 :B3_4_0 :B3_13_0 :B3_6_0 :B3_7_0 :B3_14_0 :B3_9_0 :B3_10_0 :B3_15_0" shape="246.80,557.20 253.20,557.20 253.64,554.98 254.20,554.20 254.98,553.64 255.98,553.31 257.20,553.20 257.20,546.80 254.98,546.36 254.20,545.80 253.64,545.02 253.31,544.02 253.20,542.80 246.80,542.80 246.36,545.02 245.80,545.80 245.02,546.36 244.02,546.69 242.80,546.80 242.80,553.20 245.02,553.64 245.80,554.20 246.36,554.98 246.69,555.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="B4" type="right_before_left" x="250.00" y="700.00" incLanes="top1B4_0 C4B4_0 B3B4_0 A4B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_7_0 :B4_8_0 :B4_9_0 :B4_10_0 :B4_11_0" shape="246.80,707.20 253.20,707.20 253.64,704.98 254.20,704.20 254.98,703.64 255.98,703.31 257.20,703.20 257.20,696.80 254.98,696.36 254.20,695.80 253.64,695.02 253.31,694.02 253.20,692.80 246.80,692.80 246.36,695.02 245.80,695.80 245.02,696.36 244.02,696.69 242.80,696.80 242.80,703.20 245.02,703.64 245.80,704.20 246.36,704.98 246.69,705.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C0" type="right_before_left" x="400.00" y="100.00" incLanes="C1C0_0 D0C0_0 bottom2C0_0 B0C0_0" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_5_0 :C0_6_0 :C0_7_0 :C0_8_0 :C0_9_0 :C0_10_0 :C0_11_0" shape="396.80,107.20 403.20,107.20 403.64,104.98 404.20,104.20 404.98,103.64 405.98,103.31 407.20,103.20 407.20,96.80 404.98,96.36 404.20,95.80 403.64,95.02 403.31,94.02 403.20,92.80 396.80,92.80 396.36,95.02 395.80,95.80 395.02,96.36 394.02,96.69 392.80,96.80 392.80,103.20 395.02,103.64 395.80,104.20 396.36,104.98 396.69,105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="400.00" y="250.00" incLanes="C2C1_0 D1C1_0 C0C1_0 B1C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_12_0 :C1_3_0 :C1_4_0 :C1_13_0 :C1_6_0 :C1_7_0 :C1_14_0 :C1_9_0 :C1_10_0 :C1_15_0" shape="396.80,257.20 403.20,257.20 403.64,254.98 404.20,254.20 404.98,253.64 405.98,253.31 407.20,253.20 407.20,246.80 404.98,246.36 404.20,245.80 403.64,245.02 403.31,244.02 403.20,242.80 396.80,242.80 396.36,245.02 395.80,245.80 395.02,246.36 394.02,246.69 392.80,246.80 392.80,253.20 395.02,253.64 395.80,254.20 396.36,254.98 396.69,255.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="400.00" y="400.00" incLanes="C3C2_0 D2C2_0 C1C2_0 B2C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_12_0 :C2_3_0 :C2_4_0 :C2_13_0 :C2_6_0 :C2_7_0 :C2_14_0 :C2_9_0 :C2_10_0 :C2_15_0" shape="396.80,407.20 403.20,407.20 403.64,404.98 404.20,404.20 404.98,403.64 405.98,403.31 407.20,403.20 407.20,396.80 404.98,396.36 404.20,395.80 403.64,395.02 403.31,394.02 403.20,392.80 396.80,392.80 396.36,395.02 395.80,395.80 395.02,396.36 394.02,396.69 392.80,396.80 392.80,403.20 395.02,403.64 395.80,404.20 396.36,404.98 396.69,405.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="400.00" y="550.00" incLanes="C4C3_0 D3C3_0 C2C3_0 B3C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_12_0 :C3_3_0 :C3_4_0 :C3_13_0 :C3_6_0 :C3_7_0 :C3_14_0 :C3_9_0 :C3_10_0 :C3_15_0" shape="396.80,557.20 403.20,557.20 403.64,554.98 404.20,554.20 404.98,553.64 405.98,553.31 407.20,553.20 407.20,546.80 404.98,546.36 404.20,545.80 403.64,545.02 403.31,544.02 403.20,542.80 396.80,542.80 396.36,545.02 395.80,545.80 395.02,546.36 394.02,546.69 392.80,546.80 392.80,553.20 395.02,553.64 395.80,554.20 396.36,554.98 396.69,555.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="C4" type="right_before_left" x="400.00" y="700.00" incLanes="top2C4_0 D4C4_0 C3C4_0 B4C4_0" intLanes=":C4_0_0 :C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_5_0 :C4_6_0 :C4_7_0 :C4_8_0 :C4_9_0 :C4_10_0 :C4_11_0" shape="396.80,707.20 403.20,707.20 403.64,704.98 404.20,704.20 404.98,703.64 405.98,703.31 407.20,703.20 407.20,696.80 404.98,696.36 404.20,695.80 403.64,695.02 403.31,694.02 403.20,692.80 396.80,692.80 396.36,695.02 395.80,695.80 395.02,696.36 394.02,696.69 392.80,696.80 392.80,703.20 395.02,703.64 395.80,704.20 396.36,704.98 396.69,705.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D0" type="right_before_left" x="550.00" y="100.00" incLanes="D1D0_0 E0D0_0 bottom3D0_0 C0D0_0" intLanes=":D0_0_0 :D0_1_0 :D0_2_0 :D0_3_0 :D0_4_0 :D0_5_0 :D0_6_0 :D0_7_0 :D0_8_0 :D0_9_0 :D0_10_0 :D0_11_0" shape="546.80,107.20 553.20,107.20 553.64,104.98 554.20,104.20 554.98,103.64 555.98,103.31 557.20,103.20 557.20,96.80 554.98,96.36 554.20,95.80 553.64,95.02 553.31,94.02 553.20,92.80 546.80,92.80 546.36,95.02 545.80,95.80 545.02,96.36 544.02,96.69 542.80,96.80 542.80,103.20 545.02,103.64 545.80,104.20 546.36,104.98 546.69,105.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="550.00" y="250.00" incLanes="D2D1_0 E1D1_0 D0D1_0 C1D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_12_0 :D1_3_0 :D1_4_0 :D1_13_0 :D1_6_0 :D1_7_0 :D1_14_0 :D1_9_0 :D1_10_0 :D1_15_0" shape="546.80,257.20 553.20,257.20 553.64,254.98 554.20,254.20 554.98,253.64 555.98,253.31 557.20,253.20 557.20,246.80 554.98,246.36 554.20,245.80 553.64,245.02 553.31,244.02 553.20,242.80 546.80,242.80 546.36,245.02 545.80,245.80 545.02,246.36 544.02,246.69 542.80,246.80 542.80,253.20 545.02,253.64 545.80,254.20 546.36,254.98 546.69,255.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D2" type="traffic_light" x="550.00" y="400.00" incLanes="D3D2_0 E2D2_0 D1D2_0 C2D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_12_0 :D2_3_0 :D2_4_0 :D2_13_0 :D2_6_0 :D2_7_0 :D2_14_0 :D2_9_0 :D2_10_0 :D2_15_0" shape="546.80,407.20 553.20,407.20 553.64,404.98 554.20,404.20 554.98,403.64 555.98,403.31 557.20,403.20 557.20,396.80 554.98,396.36 554.20,395.80 553.64,395.02 553.31,394.02 553.20,392.80 546.80,392.80 546.36,395.02 545.80,395.80 545.02,396.36 544.02,396.69 542.80,396.80 542.80,403.20 545.02,403.64 545.80,404.20 546.36,404.98 546.69,405.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D3" type="traffic_light" x="550.00" y="550.00" incLanes="D4D3_0 E3D3_0 D2D3_0 C3D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_12_0 :D3_3_0 :D3_4_0 :D3_13_0 :D3_6_0 :D3_7_0 :D3_14_0 :D3_9_0 :D3_10_0 :D3_15_0" shape="546.80,557.20 553.20,557.20 553.64,554.98 554.20,554.20 554.98,553.64 555.98,553.31 557.20,553.20 557.20,546.80 554.98,546.36 554.20,545.80 553.64,545.02 553.31,544.02 553.20,542.80 546.80,542.80 546.36,545.02 545.80,545.80 545.02,546.36 544.02,546.69 542.80,546.80 542.80,553.20 545.02,553.64 545.80,554.20 546.36,554.98 546.69,555.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="D4" type="right_before_left" x="550.00" y="700.00" incLanes="top3D4_0 E4D4_0 D3D4_0 C4D4_0" intLanes=":D4_0_0 :D4_1_0 :D4_2_0 :D4_3_0 :D4_4_0 :D4_5_0 :D4_6_0 :D4_7_0 :D4_8_0 :D4_9_0 :D4_10_0 :D4_11_0" shape="546.80,707.20 553.20,707.20 553.64,704.98 554.20,704.20 554.98,703.64 555.98,703.31 557.20,703.20 557.20,696.80 554.98,696.36 554.20,695.80 553.64,695.02 553.31,694.02 553.20,692.80 546.80,692.80 546.36,695.02 545.80,695.80 545.02,696.36 544.02,696.69 542.80,696.80 542.80,703.20 545.02,703.64 545.80,704.20 546.36,704.98 546.69,705.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="E0" type="priority" x="700.00" y="100.00" incLanes="E1E0_0 right0E0_0 bottom4E0_0 D0E0_0" intLanes=":E0_0_0 :E0_1_0 :E0_2_0 :E0_3_0 :E0_4_0 :E0_12_0 :E0_6_0 :E0_7_0 :E0_8_0 :E0_9_0 :E0_10_0 :E0_13_0" shape="696.80,107.20 703.20,107.20 703.64,104.98 704.20,104.20 704.98,103.64 705.98,103.31 707.20,103.20 707.20,96.80 704.98,96.36 704.20,95.80 703.64,95.02 703.31,94.02 703.20,92.80 696.80,92.80 696.36,95.02 695.80,95.80 695.02,96.36 694.02,96.69 692.80,96.80 692.80,103.20 695.02,103.64 695.80,104.20 696.36,104.98 696.69,105.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E1" type="priority" x="700.00" y="250.00" incLanes="E2E1_0 right1E1_0 E0E1_0 D1E1_0" intLanes=":E1_0_0 :E1_1_0 :E1_2_0 :E1_3_0 :E1_4_0 :E1_12_0 :E1_6_0 :E1_7_0 :E1_8_0 :E1_9_0 :E1_10_0 :E1_13_0" shape="696.80,257.20 703.20,257.20 703.64,254.98 704.20,254.20 704.98,253.64 705.98,253.31 707.20,253.20 707.20,246.80 704.98,246.36 704.20,245.80 703.64,245.02 703.31,244.02 703.20,242.80 696.80,242.80 696.36,245.02 695.80,245.80 695.02,246.36 694.02,246.69 692.80,246.80 692.80,253.20 695.02,253.64 695.80,254.20 696.36,254.98 696.69,255.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E2" type="priority" x="700.00" y="400.00" incLanes="E3E2_0 right2E2_0 E1E2_0 D2E2_0" intLanes=":E2_0_0 :E2_1_0 :E2_2_0 :E2_3_0 :E2_4_0 :E2_12_0 :E2_6_0 :E2_7_0 :E2_8_0 :E2_9_0 :E2_10_0 :E2_13_0" shape="696.80,407.20 703.20,407.20 703.64,404.98 704.20,404.20 704.98,403.64 705.98,403.31 707.20,403.20 707.20,396.80 704.98,396.36 704.20,395.80 703.64,395.02 703.31,394.02 703.20,392.80 696.80,392.80 696.36,395.02 695.80,395.80 695.02,396.36 694.02,396.69 692.80,396.80 692.80,403.20 695.02,403.64 695.80,404.20 696.36,404.98 696.69,405.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E3" type="priority" x="700.00" y="550.00" incLanes="E4E3_0 right3E3_0 E2E3_0 D3E3_0" intLanes=":E3_0_0 :E3_1_0 :E3_2_0 :E3_3_0 :E3_4_0 :E3_12_0 :E3_6_0 :E3_7_0 :E3_8_0 :E3_9_0 :E3_10_0 :E3_13_0" shape="696.80,557.20 703.20,557.20 703.64,554.98 704.20,554.20 704.98,553.64 705.98,553.31 707.20,553.20 707.20,546.80 704.98,546.36 704.20,545.80 703.64,545.02 703.31,544.02 703.20,542.80 696.80,542.80 696.36,545.02 695.80,545.80 695.02,546.36 694.02,546.69 692.80,546.80 692.80,553.20 695.02,553.64 695.80,554.20 696.36,554.98 696.69,555.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E4" type="priority" x="700.00" y="700.00" incLanes="top4E4_0 right4E4_0 E3E4_0 D4E4_0" intLanes=":E4_0_0 :E4_1_0 :E4_2_0 :E4_3_0 :E4_4_0 :E4_12_0 :E4_6_0 :E4_7_0 :E4_8_0 :E4_9_0 :E4_10_0 :E4_13_0" shape="696.80,707.20 703.20,707.20 703.64,704.98 704.20,704.20 704.98,703.64 705.98,703.31 707.20,703.20 707.20,696.80 704.98,696.36 704.20,695.80 703.64,695.02 703.31,694.02 703.20,692.80 696.80,692.80 696.36,695.02 695.80,695.80 695.02,696.36 694.02,696.69 692.80,696.80 692.80,703.20 695.02,703.64 695.80,704.20 696.36,704.98 696.69,705.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="100.00" y="0.00" incLanes="A0bottom0_0" intLanes="" shape="100.00,0.00 96.80,0.00 100.00,0.00" fringe="outer"/>
    <junction id="bottom1" type="dead_end" x="250.00" y="0.00" incLanes="B0bottom1_0" intLanes="" shape="250.00,0.00 246.80,0.00 250.00,0.00" fringe="outer"/>
    <junction id="bottom2" type="dead_end" x="400.00" y="0.00" incLanes="C0bottom2_0" intLanes="" shape="400.00,0.00 396.80,0.00 400.00,0.00" fringe="outer"/>
    <junction id="bottom3" type="dead_end" x="550.00" y="0.00" incLanes="D0bottom3_0" intLanes="" shape="550.00,0.00 546.80,0.00 550.00,0.00" fringe="outer"/>
    <junction id="bottom4" type="dead_end" x="700.00" y="0.00" incLanes="E0bottom4_0" intLanes="" shape="700.00,0.00 696.80,0.00 700.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="100.00" incLanes="A0left0_0" intLanes="" shape="0.00,100.00 0.00,103.20 0.00,100.00" fringe="outer"/>
    <junction id="left1" type="dead_end" x="0.00" y="250.00" incLanes="A1left1_0" intLanes="" shape="0.00,250.00 0.00,253.20 0.00,250.00" fringe="outer"/>
    <junction id="left2" type="dead_end" x="0.00" y="400.00" incLanes="A2left2_0" intLanes="" shape="0.00,400.00 0.00,403.20 0.00,400.00" fringe="outer"/>
    <junction id="left3" type="dead_end" x="0.00" y="550.00" incLanes="A3left3_0" intLanes="" shape="0.00,550.00 0.00,553.20 0.00,550.00" fringe="outer"/>
    <junction id="left4" type="dead_end" x="0.00" y="700.00" incLanes="A4left4_0" intLanes="" shape="0.00,700.00 0.00,703.20 0.00,700.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="800.00" y="100.00" incLanes="E0right0_0" intLanes="" shape="800.00,100.00 800.00,96.80 800.00,100.00" fringe="outer"/>
    <junction id="right1" type="dead_end" x="800.00" y="250.00" incLanes="E1right1_0" intLanes="" shape="800.00,250.00 800.00,246.80 800.00,250.00" fringe="outer"/>
    <junction id="right2" type="dead_end" x="800.00" y="400.00" incLanes="E2right2_0" intLanes="" shape="800.00,400.00 800.00,396.80 800.00,400.00" fringe="outer"/>
    <junction id="right3" type="dead_end" x="800.00" y="550.00" incLanes="E3right3_0" intLanes="" shape="800.00,550.00 800.00,546.80 800.00,550.00" fringe="outer"/>
    <junction id="right4" type="dead_end" x="800.00" y="700.00" incLanes="E4right4_0" intLanes="" shape="800.00,700.00 800.00,696.80 800.00,700.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="100.00" y="800.00" incLanes="A4top0_0" intLanes="" shape="100.00,800.00 103.20,800.00 100.00,800.00" fringe="outer"/>
    <junction id="top1" type="dead_end" x="250.00" y="800.00" incLanes="B4top1_0" intLanes="" shape="250.00,800.00 253.20,800.00 250.00,800.00" fringe="outer"/>
    <junction id="top2" type="dead_end" x="400.00" y="800.00" incLanes="C4top2_0" intLanes="" shape="400.00,800.00 403.20,800.00 400.00,800.00" fringe="outer"/>
    <junction id="top3" type="dead_end" x="550.00" y="800.00" incLanes="D4top3_0" intLanes="" shape="550.00,800.00 553.20,800.00 550.00,800.00" fringe="outer"/>
    <junction id="top4" type="dead_end" x="700.00" y="800.00" incLanes="E4top4_0" intLanes="" shape="700.00,800.00 703.20,800.00 700.00,800.00" fringe="outer"/>

    <junction id=":A0_12_0" type="internal" x="103.20" y="100.96" incLanes=":A0_5_0 left0A0_0" intLanes=":A0_1_0 :A0_2_0 :A0_7_0 :A0_8_0 :A0_9_0 :A0_10_0"/>
    <junction id=":A0_13_0" type="internal" x="96.80" y="99.04" incLanes=":A0_11_0 B0A0_0" intLanes=":A0_1_0 :A0_2_0 :A0_3_0 :A0_4_0 :A0_7_0 :A0_8_0"/>
    <junction id=":A1_12_0" type="internal" x="103.20" y="250.96" incLanes=":A1_5_0 left1A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0"/>
    <junction id=":A1_13_0" type="internal" x="96.80" y="249.04" incLanes=":A1_11_0 B1A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_7_0 :A1_8_0"/>
    <junction id=":A2_12_0" type="internal" x="103.20" y="400.96" incLanes=":A2_5_0 left2A2_0" intLanes=":A2_1_0 :A2_2_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_10_0"/>
    <junction id=":A2_13_0" type="internal" x="96.80" y="399.04" incLanes=":A2_11_0 B2A2_0" intLanes=":A2_1_0 :A2_2_0 :A2_3_0 :A2_4_0 :A2_7_0 :A2_8_0"/>
    <junction id=":A3_12_0" type="internal" x="103.20" y="550.96" incLanes=":A3_5_0 left3A3_0" intLanes=":A3_1_0 :A3_2_0 :A3_7_0 :A3_8_0 :A3_9_0 :A3_10_0"/>
    <junction id=":A3_13_0" type="internal" x="96.80" y="549.04" incLanes=":A3_11_0 B3A3_0" intLanes=":A3_1_0 :A3_2_0 :A3_3_0 :A3_4_0 :A3_7_0 :A3_8_0"/>
    <junction id=":A4_12_0" type="internal" x="103.20" y="700.96" incLanes=":A4_5_0 left4A4_0" intLanes=":A4_1_0 :A4_2_0 :A4_7_0 :A4_8_0 :A4_9_0 :A4_10_0"/>
    <junction id=":A4_13_0" type="internal" x="96.80" y="699.04" incLanes=":A4_11_0 B4A4_0" intLanes=":A4_1_0 :A4_2_0 :A4_3_0 :A4_4_0 :A4_7_0 :A4_8_0"/>
    <junction id=":B1_12_0" type="internal" x="249.04" y="253.20" incLanes=":B1_2_0 B0B1_0" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_13_0" type="internal" x="253.20" y="250.96" incLanes=":B1_5_0 A1B1_0" intLanes=":B1_1_0 :B1_2_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0"/>
    <junction id=":B1_14_0" type="internal" x="250.96" y="246.80" incLanes=":B1_8_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0"/>
    <junction id=":B1_15_0" type="internal" x="246.80" y="249.04" incLanes=":B1_11_0 C1B1_0" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_7_0 :B1_8_0"/>
    <junction id=":B2_12_0" type="internal" x="249.04" y="403.20" incLanes=":B2_2_0 B1B2_0" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_13_0" type="internal" x="253.20" y="400.96" incLanes=":B2_5_0 A2B2_0" intLanes=":B2_1_0 :B2_2_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0"/>
    <junction id=":B2_14_0" type="internal" x="250.96" y="396.80" incLanes=":B2_8_0 B3B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_15_0" type="internal" x="246.80" y="399.04" incLanes=":B2_11_0 C2B2_0" intLanes=":B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_7_0 :B2_8_0"/>
    <junction id=":B3_12_0" type="internal" x="249.04" y="553.20" incLanes=":B3_2_0 B2B3_0" intLanes=":B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B3_13_0" type="internal" x="253.20" y="550.96" incLanes=":B3_5_0 A3B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0"/>
    <junction id=":B3_14_0" type="internal" x="250.96" y="546.80" incLanes=":B3_8_0 B4B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_4_0 :B3_5_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B3_15_0" type="internal" x="246.80" y="549.04" incLanes=":B3_11_0 C3B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_7_0 :B3_8_0"/>
    <junction id=":C1_12_0" type="internal" x="399.04" y="253.20" incLanes=":C1_2_0 C0C1_0" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C1_13_0" type="internal" x="403.20" y="250.96" incLanes=":C1_5_0 B1C1_0" intLanes=":C1_1_0 :C1_2_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0"/>
    <junction id=":C1_14_0" type="internal" x="400.96" y="246.80" incLanes=":C1_8_0 C2C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0"/>
    <junction id=":C1_15_0" type="internal" x="396.80" y="249.04" incLanes=":C1_11_0 D1C1_0" intLanes=":C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_7_0 :C1_8_0"/>
    <junction id=":C2_12_0" type="internal" x="399.04" y="403.20" incLanes=":C2_2_0 C1C2_0" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C2_13_0" type="internal" x="403.20" y="400.96" incLanes=":C2_5_0 B2C2_0" intLanes=":C2_1_0 :C2_2_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0"/>
    <junction id=":C2_14_0" type="internal" x="400.96" y="396.80" incLanes=":C2_8_0 C3C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_5_0 :C2_10_0 :C2_11_0"/>
    <junction id=":C2_15_0" type="internal" x="396.80" y="399.04" incLanes=":C2_11_0 D2C2_0" intLanes=":C2_1_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0"/>
    <junction id=":C3_12_0" type="internal" x="399.04" y="553.20" incLanes=":C3_2_0 C2C3_0" intLanes=":C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_10_0 :C3_11_0"/>
    <junction id=":C3_13_0" type="internal" x="403.20" y="550.96" incLanes=":C3_5_0 B3C3_0" intLanes=":C3_1_0 :C3_2_0 :C3_7_0 :C3_8_0 :C3_9_0 :C3_10_0"/>
    <junction id=":C3_14_0" type="internal" x="400.96" y="546.80" incLanes=":C3_8_0 C4C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_5_0 :C3_10_0 :C3_11_0"/>
    <junction id=":C3_15_0" type="internal" x="396.80" y="549.04" incLanes=":C3_11_0 D3C3_0" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_7_0 :C3_8_0"/>
    <junction id=":D1_12_0" type="internal" x="549.04" y="253.20" incLanes=":D1_2_0 D0D1_0" intLanes=":D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D1_13_0" type="internal" x="553.20" y="250.96" incLanes=":D1_5_0 C1D1_0" intLanes=":D1_1_0 :D1_2_0 :D1_7_0 :D1_8_0 :D1_9_0 :D1_10_0"/>
    <junction id=":D1_14_0" type="internal" x="550.96" y="246.80" incLanes=":D1_8_0 D2D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_5_0 :D1_10_0 :D1_11_0"/>
    <junction id=":D1_15_0" type="internal" x="546.80" y="249.04" incLanes=":D1_11_0 E1D1_0" intLanes=":D1_1_0 :D1_2_0 :D1_3_0 :D1_4_0 :D1_7_0 :D1_8_0"/>
    <junction id=":D2_12_0" type="internal" x="549.04" y="403.20" incLanes=":D2_2_0 D1D2_0" intLanes=":D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D2_13_0" type="internal" x="553.20" y="400.96" incLanes=":D2_5_0 C2D2_0" intLanes=":D2_1_0 :D2_2_0 :D2_7_0 :D2_8_0 :D2_9_0 :D2_10_0"/>
    <junction id=":D2_14_0" type="internal" x="550.96" y="396.80" incLanes=":D2_8_0 D3D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_4_0 :D2_5_0 :D2_10_0 :D2_11_0"/>
    <junction id=":D2_15_0" type="internal" x="546.80" y="399.04" incLanes=":D2_11_0 E2D2_0" intLanes=":D2_1_0 :D2_2_0 :D2_3_0 :D2_4_0 :D2_7_0 :D2_8_0"/>
    <junction id=":D3_12_0" type="internal" x="549.04" y="553.20" incLanes=":D3_2_0 D2D3_0" intLanes=":D3_4_0 :D3_5_0 :D3_6_0 :D3_7_0 :D3_10_0 :D3_11_0"/>
    <junction id=":D3_13_0" type="internal" x="553.20" y="550.96" incLanes=":D3_5_0 C3D3_0" intLanes=":D3_1_0 :D3_2_0 :D3_7_0 :D3_8_0 :D3_9_0 :D3_10_0"/>
    <junction id=":D3_14_0" type="internal" x="550.96" y="546.80" incLanes=":D3_8_0 D4D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_4_0 :D3_5_0 :D3_10_0 :D3_11_0"/>
    <junction id=":D3_15_0" type="internal" x="546.80" y="549.04" incLanes=":D3_11_0 E3D3_0" intLanes=":D3_1_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_7_0 :D3_8_0"/>
    <junction id=":E0_12_0" type="internal" x="703.20" y="100.96" incLanes=":E0_5_0 D0E0_0" intLanes=":E0_1_0 :E0_2_0 :E0_7_0 :E0_8_0 :E0_9_0 :E0_10_0"/>
    <junction id=":E0_13_0" type="internal" x="696.80" y="99.04" incLanes=":E0_11_0 right0E0_0" intLanes=":E0_1_0 :E0_2_0 :E0_3_0 :E0_4_0 :E0_7_0 :E0_8_0"/>
    <junction id=":E1_12_0" type="internal" x="703.20" y="250.96" incLanes=":E1_5_0 D1E1_0" intLanes=":E1_1_0 :E1_2_0 :E1_7_0 :E1_8_0 :E1_9_0 :E1_10_0"/>
    <junction id=":E1_13_0" type="internal" x="696.80" y="249.04" incLanes=":E1_11_0 right1E1_0" intLanes=":E1_1_0 :E1_2_0 :E1_3_0 :E1_4_0 :E1_7_0 :E1_8_0"/>
    <junction id=":E2_12_0" type="internal" x="703.20" y="400.96" incLanes=":E2_5_0 D2E2_0" intLanes=":E2_1_0 :E2_2_0 :E2_7_0 :E2_8_0 :E2_9_0 :E2_10_0"/>
    <junction id=":E2_13_0" type="internal" x="696.80" y="399.04" incLanes=":E2_11_0 right2E2_0" intLanes=":E2_1_0 :E2_2_0 :E2_3_0 :E2_4_0 :E2_7_0 :E2_8_0"/>
    <junction id=":E3_12_0" type="internal" x="703.20" y="550.96" incLanes=":E3_5_0 D3E3_0" intLanes=":E3_1_0 :E3_2_0 :E3_7_0 :E3_8_0 :E3_9_0 :E3_10_0"/>
    <junction id=":E3_13_0" type="internal" x="696.80" y="549.04" incLanes=":E3_11_0 right3E3_0" intLanes=":E3_1_0 :E3_2_0 :E3_3_0 :E3_4_0 :E3_7_0 :E3_8_0"/>
    <junction id=":E4_12_0" type="internal" x="703.20" y="700.96" incLanes=":E4_5_0 D4E4_0" intLanes=":E4_1_0 :E4_2_0 :E4_7_0 :E4_8_0 :E4_9_0 :E4_10_0"/>
    <junction id=":E4_13_0" type="internal" x="696.80" y="699.04" incLanes=":E4_11_0 right4E4_0" intLanes=":E4_1_0 :E4_2_0 :E4_3_0 :E4_4_0 :E4_7_0 :E4_8_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_6_0" dir="r" state="m"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_7_0" dir="s" state="m"/>
    <connection from="A0A1" to="A1left1" fromLane="0" toLane="0" via=":A1_8_0" dir="l" state="m"/>
    <connection from="A0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_9_0" dir="r" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_10_0" dir="s" state="="/>
    <connection from="A0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_11_0" dir="l" state="="/>
    <connection from="A1A0" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" dir="r" state="m"/>
    <connection from="A1A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" dir="s" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_2_0" dir="l" state="m"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_6_0" dir="r" state="m"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_7_0" dir="s" state="m"/>
    <connection from="A1A2" to="A2left2" fromLane="0" toLane="0" via=":A2_8_0" dir="l" state="m"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="O"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="A2A1" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" dir="r" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" dir="s" state="m"/>
    <connection from="A2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_2_0" dir="l" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_6_0" dir="r" state="m"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_7_0" dir="s" state="m"/>
    <connection from="A2A3" to="A3left3" fromLane="0" toLane="0" via=":A3_8_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="r" state="O"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="A2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="A3A2" to="A2left2" fromLane="0" toLane="0" via=":A2_0_0" dir="r" state="m"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_1_0" dir="s" state="m"/>
    <connection from="A3A2" to="A2B2" fromLane="0" toLane="0" via=":A2_2_0" dir="l" state="m"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_6_0" dir="r" state="m"/>
    <connection from="A3A4" to="A4top0" fromLane="0" toLane="0" via=":A4_7_0" dir="s" state="m"/>
    <connection from="A3A4" to="A4left4" fromLane="0" toLane="0" via=":A4_8_0" dir="l" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="r" state="O"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_10_0" tl="B3" linkIndex="10" dir="s" state="O"/>
    <connection from="A3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="A4A3" to="A3left3" fromLane="0" toLane="0" via=":A3_0_0" dir="r" state="m"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_1_0" dir="s" state="m"/>
    <connection from="A4A3" to="A3B3" fromLane="0" toLane="0" via=":A3_2_0" dir="l" state="m"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_9_0" dir="r" state="M"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_10_0" dir="s" state="="/>
    <connection from="A4B4" to="B4top1" fromLane="0" toLane="0" via=":B4_11_0" dir="l" state="="/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_3_0" dir="r" state="M"/>
    <connection from="B0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_4_0" dir="s" state="M"/>
    <connection from="B0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_5_0" dir="l" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_7_0" tl="B1" linkIndex="7" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_9_0" dir="r" state="M"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_10_0" dir="s" state="="/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_11_0" dir="l" state="="/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" dir="r" state="M"/>
    <connection from="B1A1" to="A1left1" fromLane="0" toLane="0" via=":A1_4_0" dir="s" state="M"/>
    <connection from="B1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_5_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="M"/>
    <connection from="B1B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" dir="s" state="="/>
    <connection from="B1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_2_0" dir="l" state="="/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_6_0" tl="B2" linkIndex="6" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_7_0" tl="B2" linkIndex="7" dir="s" state="o"/>
    <connection from="B1B2" to="B2A2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="r" state="O"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_10_0" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_3_0" dir="r" state="M"/>
    <connection from="B2A2" to="A2left2" fromLane="0" toLane="0" via=":A2_4_0" dir="s" state="M"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_5_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_6_0" tl="B3" linkIndex="6" dir="r" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_7_0" tl="B3" linkIndex="7" dir="s" state="o"/>
    <connection from="B2B3" to="B3A3" fromLane="0" toLane="0" via=":B3_8_0" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="O"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_10_0" tl="C2" linkIndex="10" dir="s" state="O"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_3_0" dir="r" state="M"/>
    <connection from="B3A3" to="A3left3" fromLane="0" toLane="0" via=":A3_4_0" dir="s" state="M"/>
    <connection from="B3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_5_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_2_0" tl="B2" linkIndex="2" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_6_0" dir="r" state="M"/>
    <connection from="B3B4" to="B4top1" fromLane="0" toLane="0" via=":B4_7_0" dir="s" state="="/>
    <connection from="B3B4" to="B4A4" fromLane="0" toLane="0" via=":B4_8_0" dir="l" state="="/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_9_0" tl="C3" linkIndex="9" dir="r" state="O"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_10_0" tl="C3" linkIndex="10" dir="s" state="O"/>
    <connection from="B3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="B4A4" to="A4top0" fromLane="0" toLane="0" via=":A4_3_0" dir="r" state="M"/>
    <connection from="B4A4" to="A4left4" fromLane="0" toLane="0" via=":A4_4_0" dir="s" state="M"/>
    <connection from="B4A4" to="A4A3" fromLane="0" toLane="0" via=":A4_5_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="o"/>
    <connection from="B4B3" to="B3C3" fromLane="0" toLane="0" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_9_0" dir="r" state="M"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_10_0" dir="s" state="="/>
    <connection from="B4C4" to="C4top2" fromLane="0" toLane="0" via=":C4_11_0" dir="l" state="="/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_3_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_4_0" dir="s" state="="/>
    <connection from="C0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_5_0" dir="l" state="="/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_6_0" tl="C1" linkIndex="6" dir="r" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_7_0" tl="C1" linkIndex="7" dir="s" state="o"/>
    <connection from="C0C1" to="C1B1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="C0D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_9_0" dir="r" state="M"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_10_0" dir="s" state="="/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_11_0" dir="l" state="="/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="O"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="s" state="O"/>
    <connection from="C1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" dir="s" state="="/>
    <connection from="C1C0" to="C0D0" fromLane="0" toLane="0" via=":C0_2_0" dir="l" state="="/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_6_0" tl="C2" linkIndex="6" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_7_0" tl="C2" linkIndex="7" dir="s" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="r" state="O"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_10_0" tl="D1" linkIndex="10" dir="s" state="O"/>
    <connection from="C1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="O"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="s" state="O"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="0" toLane="0" via=":C1_2_0" tl="C1" linkIndex="2" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_6_0" tl="C3" linkIndex="6" dir="r" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_7_0" tl="C3" linkIndex="7" dir="s" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_9_0" tl="D2" linkIndex="9" dir="r" state="O"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_10_0" tl="D2" linkIndex="10" dir="s" state="O"/>
    <connection from="C2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="O"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="s" state="O"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="0" toLane="0" via=":C2_2_0" tl="C2" linkIndex="2" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_6_0" dir="r" state="M"/>
    <connection from="C3C4" to="C4top2" fromLane="0" toLane="0" via=":C4_7_0" dir="s" state="="/>
    <connection from="C3C4" to="C4B4" fromLane="0" toLane="0" via=":C4_8_0" dir="l" state="="/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_9_0" tl="D3" linkIndex="9" dir="r" state="O"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_10_0" tl="D3" linkIndex="10" dir="s" state="O"/>
    <connection from="C3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="C4B4" to="B4top1" fromLane="0" toLane="0" via=":B4_3_0" dir="r" state="M"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_4_0" dir="s" state="="/>
    <connection from="C4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_5_0" dir="l" state="="/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="o"/>
    <connection from="C4C3" to="C3D3" fromLane="0" toLane="0" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_9_0" dir="r" state="M"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_10_0" dir="s" state="="/>
    <connection from="C4D4" to="D4top3" fromLane="0" toLane="0" via=":D4_11_0" dir="l" state="="/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_3_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_4_0" dir="s" state="="/>
    <connection from="D0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_5_0" dir="l" state="="/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_6_0" tl="D1" linkIndex="6" dir="r" state="o"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_7_0" tl="D1" linkIndex="7" dir="s" state="o"/>
    <connection from="D0D1" to="D1C1" fromLane="0" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="l" state="o"/>
    <connection from="D0E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_9_0" dir="r" state="M"/>
    <connection from="D0E0" to="E0right0" fromLane="0" toLane="0" via=":E0_10_0" dir="s" state="M"/>
    <connection from="D0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_11_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" tl="C1" linkIndex="3" dir="r" state="O"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="s" state="O"/>
    <connection from="D1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="M"/>
    <connection from="D1D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_1_0" dir="s" state="="/>
    <connection from="D1D0" to="D0E0" fromLane="0" toLane="0" via=":D0_2_0" dir="l" state="="/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_6_0" tl="D2" linkIndex="6" dir="r" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_7_0" tl="D2" linkIndex="7" dir="s" state="o"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_8_0" tl="D2" linkIndex="8" dir="l" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_9_0" dir="r" state="M"/>
    <connection from="D1E1" to="E1right1" fromLane="0" toLane="0" via=":E1_10_0" dir="s" state="M"/>
    <connection from="D1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_11_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_3_0" tl="C2" linkIndex="3" dir="r" state="O"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="s" state="O"/>
    <connection from="D2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="o"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="o"/>
    <connection from="D2D1" to="D1E1" fromLane="0" toLane="0" via=":D1_2_0" tl="D1" linkIndex="2" dir="l" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_6_0" tl="D3" linkIndex="6" dir="r" state="o"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_7_0" tl="D3" linkIndex="7" dir="s" state="o"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_8_0" tl="D3" linkIndex="8" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_9_0" dir="r" state="M"/>
    <connection from="D2E2" to="E2right2" fromLane="0" toLane="0" via=":E2_10_0" dir="s" state="M"/>
    <connection from="D2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_11_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_3_0" tl="C3" linkIndex="3" dir="r" state="O"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="s" state="O"/>
    <connection from="D3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="o"/>
    <connection from="D3D2" to="D2E2" fromLane="0" toLane="0" via=":D2_2_0" tl="D2" linkIndex="2" dir="l" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_6_0" dir="r" state="M"/>
    <connection from="D3D4" to="D4top3" fromLane="0" toLane="0" via=":D4_7_0" dir="s" state="="/>
    <connection from="D3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_8_0" dir="l" state="="/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_9_0" dir="r" state="M"/>
    <connection from="D3E3" to="E3right3" fromLane="0" toLane="0" via=":E3_10_0" dir="s" state="M"/>
    <connection from="D3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_11_0" dir="l" state="m"/>
    <connection from="D4C4" to="C4top2" fromLane="0" toLane="0" via=":C4_3_0" dir="r" state="M"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_4_0" dir="s" state="="/>
    <connection from="D4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_5_0" dir="l" state="="/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="o"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="o"/>
    <connection from="D4D3" to="D3E3" fromLane="0" toLane="0" via=":D3_2_0" tl="D3" linkIndex="2" dir="l" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_9_0" dir="r" state="M"/>
    <connection from="D4E4" to="E4right4" fromLane="0" toLane="0" via=":E4_10_0" dir="s" state="M"/>
    <connection from="D4E4" to="E4top4" fromLane="0" toLane="0" via=":E4_11_0" dir="l" state="m"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_3_0" dir="r" state="M"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_4_0" dir="s" state="="/>
    <connection from="E0D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_5_0" dir="l" state="="/>
    <connection from="E0E1" to="E1right1" fromLane="0" toLane="0" via=":E1_6_0" dir="r" state="m"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_7_0" dir="s" state="m"/>
    <connection from="E0E1" to="E1D1" fromLane="0" toLane="0" via=":E1_8_0" dir="l" state="m"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_3_0" tl="D1" linkIndex="3" dir="r" state="O"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="s" state="O"/>
    <connection from="E1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="l" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" dir="r" state="m"/>
    <connection from="E1E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_1_0" dir="s" state="m"/>
    <connection from="E1E0" to="E0right0" fromLane="0" toLane="0" via=":E0_2_0" dir="l" state="m"/>
    <connection from="E1E2" to="E2right2" fromLane="0" toLane="0" via=":E2_6_0" dir="r" state="m"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_7_0" dir="s" state="m"/>
    <connection from="E1E2" to="E2D2" fromLane="0" toLane="0" via=":E2_8_0" dir="l" state="m"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_3_0" tl="D2" linkIndex="3" dir="r" state="O"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_4_0" tl="D2" linkIndex="4" dir="s" state="O"/>
    <connection from="E2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="l" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" dir="r" state="m"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" dir="s" state="m"/>
    <connection from="E2E1" to="E1right1" fromLane="0" toLane="0" via=":E1_2_0" dir="l" state="m"/>
    <connection from="E2E3" to="E3right3" fromLane="0" toLane="0" via=":E3_6_0" dir="r" state="m"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_7_0" dir="s" state="m"/>
    <connection from="E2E3" to="E3D3" fromLane="0" toLane="0" via=":E3_8_0" dir="l" state="m"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_3_0" tl="D3" linkIndex="3" dir="r" state="O"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_4_0" tl="D3" linkIndex="4" dir="s" state="O"/>
    <connection from="E3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_5_0" tl="D3" linkIndex="5" dir="l" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" dir="r" state="m"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" dir="s" state="m"/>
    <connection from="E3E2" to="E2right2" fromLane="0" toLane="0" via=":E2_2_0" dir="l" state="m"/>
    <connection from="E3E4" to="E4right4" fromLane="0" toLane="0" via=":E4_6_0" dir="r" state="m"/>
    <connection from="E3E4" to="E4top4" fromLane="0" toLane="0" via=":E4_7_0" dir="s" state="m"/>
    <connection from="E3E4" to="E4D4" fromLane="0" toLane="0" via=":E4_8_0" dir="l" state="m"/>
    <connection from="E4D4" to="D4top3" fromLane="0" toLane="0" via=":D4_3_0" dir="r" state="M"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_4_0" dir="s" state="="/>
    <connection from="E4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_5_0" dir="l" state="="/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" dir="r" state="m"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" dir="s" state="m"/>
    <connection from="E4E3" to="E3right3" fromLane="0" toLane="0" via=":E3_2_0" dir="l" state="m"/>
    <connection from="bottom0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_6_0" dir="r" state="m"/>
    <connection from="bottom0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_7_0" dir="s" state="m"/>
    <connection from="bottom0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_8_0" dir="l" state="m"/>
    <connection from="bottom1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_6_0" dir="r" state="M"/>
    <connection from="bottom1B0" to="B0B1" fromLane="0" toLane="0" via=":B0_7_0" dir="s" state="="/>
    <connection from="bottom1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_8_0" dir="l" state="="/>
    <connection from="bottom2C0" to="C0D0" fromLane="0" toLane="0" via=":C0_6_0" dir="r" state="M"/>
    <connection from="bottom2C0" to="C0C1" fromLane="0" toLane="0" via=":C0_7_0" dir="s" state="="/>
    <connection from="bottom2C0" to="C0B0" fromLane="0" toLane="0" via=":C0_8_0" dir="l" state="="/>
    <connection from="bottom3D0" to="D0E0" fromLane="0" toLane="0" via=":D0_6_0" dir="r" state="M"/>
    <connection from="bottom3D0" to="D0D1" fromLane="0" toLane="0" via=":D0_7_0" dir="s" state="="/>
    <connection from="bottom3D0" to="D0C0" fromLane="0" toLane="0" via=":D0_8_0" dir="l" state="="/>
    <connection from="bottom4E0" to="E0right0" fromLane="0" toLane="0" via=":E0_6_0" dir="r" state="m"/>
    <connection from="bottom4E0" to="E0E1" fromLane="0" toLane="0" via=":E0_7_0" dir="s" state="m"/>
    <connection from="bottom4E0" to="E0D0" fromLane="0" toLane="0" via=":E0_8_0" dir="l" state="m"/>
    <connection from="left0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_9_0" dir="r" state="M"/>
    <connection from="left0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_10_0" dir="s" state="M"/>
    <connection from="left0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_11_0" dir="l" state="m"/>
    <connection from="left1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_9_0" dir="r" state="M"/>
    <connection from="left1A1" to="A1B1" fromLane="0" toLane="0" via=":A1_10_0" dir="s" state="M"/>
    <connection from="left1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_11_0" dir="l" state="m"/>
    <connection from="left2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_9_0" dir="r" state="M"/>
    <connection from="left2A2" to="A2B2" fromLane="0" toLane="0" via=":A2_10_0" dir="s" state="M"/>
    <connection from="left2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_11_0" dir="l" state="m"/>
    <connection from="left3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_9_0" dir="r" state="M"/>
    <connection from="left3A3" to="A3B3" fromLane="0" toLane="0" via=":A3_10_0" dir="s" state="M"/>
    <connection from="left3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_11_0" dir="l" state="m"/>
    <connection from="left4A4" to="A4A3" fromLane="0" toLane="0" via=":A4_9_0" dir="r" state="M"/>
    <connection from="left4A4" to="A4B4" fromLane="0" toLane="0" via=":A4_10_0" dir="s" state="M"/>
    <connection from="left4A4" to="A4top0" fromLane="0" toLane="0" via=":A4_11_0" dir="l" state="m"/>
    <connection from="right0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_3_0" dir="r" state="M"/>
    <connection from="right0E0" to="E0D0" fromLane="0" toLane="0" via=":E0_4_0" dir="s" state="M"/>
    <connection from="right0E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_5_0" dir="l" state="m"/>
    <connection from="right1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_3_0" dir="r" state="M"/>
    <connection from="right1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_4_0" dir="s" state="M"/>
    <connection from="right1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_5_0" dir="l" state="m"/>
    <connection from="right2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_3_0" dir="r" state="M"/>
    <connection from="right2E2" to="E2D2" fromLane="0" toLane="0" via=":E2_4_0" dir="s" state="M"/>
    <connection from="right2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_5_0" dir="l" state="m"/>
    <connection from="right3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_3_0" dir="r" state="M"/>
    <connection from="right3E3" to="E3D3" fromLane="0" toLane="0" via=":E3_4_0" dir="s" state="M"/>
    <connection from="right3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_5_0" dir="l" state="m"/>
    <connection from="right4E4" to="E4top4" fromLane="0" toLane="0" via=":E4_3_0" dir="r" state="M"/>
    <connection from="right4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_4_0" dir="s" state="M"/>
    <connection from="right4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_5_0" dir="l" state="m"/>
    <connection from="top0A4" to="A4left4" fromLane="0" toLane="0" via=":A4_0_0" dir="r" state="m"/>
    <connection from="top0A4" to="A4A3" fromLane="0" toLane="0" via=":A4_1_0" dir="s" state="m"/>
    <connection from="top0A4" to="A4B4" fromLane="0" toLane="0" via=":A4_2_0" dir="l" state="m"/>
    <connection from="top1B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="M"/>
    <connection from="top1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_1_0" dir="s" state="="/>
    <connection from="top1B4" to="B4C4" fromLane="0" toLane="0" via=":B4_2_0" dir="l" state="="/>
    <connection from="top2C4" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" dir="r" state="M"/>
    <connection from="top2C4" to="C4C3" fromLane="0" toLane="0" via=":C4_1_0" dir="s" state="="/>
    <connection from="top2C4" to="C4D4" fromLane="0" toLane="0" via=":C4_2_0" dir="l" state="="/>
    <connection from="top3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" dir="r" state="M"/>
    <connection from="top3D4" to="D4D3" fromLane="0" toLane="0" via=":D4_1_0" dir="s" state="="/>
    <connection from="top3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_2_0" dir="l" state="="/>
    <connection from="top4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_0_0" dir="r" state="m"/>
    <connection from="top4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_1_0" dir="s" state="m"/>
    <connection from="top4E4" to="E4right4" fromLane="0" toLane="0" via=":E4_2_0" dir="l" state="m"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_2" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_3" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_4" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_5" to="A0bottom0" fromLane="0" toLane="0" via=":A0_12_0" dir="l" state="m"/>
    <connection from=":A0_12" to="A0bottom0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_6" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_7" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_8" to="A0left0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_9" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_10" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_11" to="A0A1" fromLane="0" toLane="0" via=":A0_13_0" dir="l" state="m"/>
    <connection from=":A0_13" to="A0A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1A0" fromLane="0" toLane="0" via=":A1_12_0" dir="l" state="m"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_8" to="A1left1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_9" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1A2" fromLane="0" toLane="0" via=":A1_13_0" dir="l" state="m"/>
    <connection from=":A1_13" to="A1A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_4" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_5" to="A2A1" fromLane="0" toLane="0" via=":A2_12_0" dir="l" state="m"/>
    <connection from=":A2_12" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_7" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_8" to="A2left2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_9" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_10" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_11" to="A2A3" fromLane="0" toLane="0" via=":A2_13_0" dir="l" state="m"/>
    <connection from=":A2_13" to="A2A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_3" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_4" to="A3left3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_5" to="A3A2" fromLane="0" toLane="0" via=":A3_12_0" dir="l" state="m"/>
    <connection from=":A3_12" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_6" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_7" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_8" to="A3left3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_9" to="A3A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_10" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_11" to="A3A4" fromLane="0" toLane="0" via=":A3_13_0" dir="l" state="m"/>
    <connection from=":A3_13" to="A3A4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_0" to="A4left4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_1" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_2" to="A4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_3" to="A4top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_4" to="A4left4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_5" to="A4A3" fromLane="0" toLane="0" via=":A4_12_0" dir="l" state="m"/>
    <connection from=":A4_12" to="A4A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_6" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_7" to="A4top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_8" to="A4left4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A4_9" to="A4A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_10" to="A4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_11" to="A4top0" fromLane="0" toLane="0" via=":A4_13_0" dir="l" state="m"/>
    <connection from=":A4_13" to="A4top0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0bottom1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_8" to="B0A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_9" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_10" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_11" to="B0B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="0" via=":B1_12_0" dir="l" state="m"/>
    <connection from=":B1_12" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1B0" fromLane="0" toLane="0" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="0" via=":B1_14_0" dir="l" state="m"/>
    <connection from=":B1_14" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="0" via=":B2_12_0" dir="l" state="m"/>
    <connection from=":B2_12" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_8" to="B2A2" fromLane="0" toLane="0" via=":B2_14_0" dir="l" state="m"/>
    <connection from=":B2_14" to="B2A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" via=":B2_15_0" dir="l" state="m"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="0" via=":B3_12_0" dir="l" state="m"/>
    <connection from=":B3_12" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3B2" fromLane="0" toLane="0" via=":B3_13_0" dir="l" state="m"/>
    <connection from=":B3_13" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_6" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_7" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_8" to="B3A3" fromLane="0" toLane="0" via=":B3_14_0" dir="l" state="m"/>
    <connection from=":B3_14" to="B3A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="0" toLane="0" via=":B3_15_0" dir="l" state="m"/>
    <connection from=":B3_15" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_2" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_3" to="B4top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_6" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_7" to="B4top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_8" to="B4A4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_9" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_10" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_11" to="B4top1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0bottom2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_7" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_8" to="C0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_9" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_10" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_11" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="0" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1C0" fromLane="0" toLane="0" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_6" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="0" via=":C1_14_0" dir="l" state="m"/>
    <connection from=":C1_14" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_9" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" via=":C1_15_0" dir="l" state="m"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="0" via=":C2_12_0" dir="l" state="m"/>
    <connection from=":C2_12" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2C1" fromLane="0" toLane="0" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_6" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_8" to="C2B2" fromLane="0" toLane="0" via=":C2_14_0" dir="l" state="m"/>
    <connection from=":C2_14" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_9" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="0" via=":C2_15_0" dir="l" state="m"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_2" to="C3D3" fromLane="0" toLane="0" via=":C3_12_0" dir="l" state="m"/>
    <connection from=":C3_12" to="C3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_3" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3C2" fromLane="0" toLane="0" via=":C3_13_0" dir="l" state="m"/>
    <connection from=":C3_13" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_6" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_7" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="0" via=":C3_14_0" dir="l" state="m"/>
    <connection from=":C3_14" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="0" toLane="0" via=":C3_15_0" dir="l" state="m"/>
    <connection from=":C3_15" to="C3C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_2" to="C4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_3" to="C4top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_4" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_5" to="C4C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_6" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_7" to="C4top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_8" to="C4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_9" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_10" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_11" to="C4top2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_2" to="D0E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_3" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_4" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0bottom3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_6" to="D0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_7" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_8" to="D0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_9" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_10" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_11" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1E1" fromLane="0" toLane="0" via=":D1_12_0" dir="l" state="m"/>
    <connection from=":D1_12" to="D1E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1D0" fromLane="0" toLane="0" via=":D1_13_0" dir="l" state="m"/>
    <connection from=":D1_13" to="D1D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_6" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_8" to="D1C1" fromLane="0" toLane="0" via=":D1_14_0" dir="l" state="m"/>
    <connection from=":D1_14" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_9" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_10" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="0" via=":D1_15_0" dir="l" state="m"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_2" to="D2E2" fromLane="0" toLane="0" via=":D2_12_0" dir="l" state="m"/>
    <connection from=":D2_12" to="D2E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2D1" fromLane="0" toLane="0" via=":D2_13_0" dir="l" state="m"/>
    <connection from=":D2_13" to="D2D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_6" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_7" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_8" to="D2C2" fromLane="0" toLane="0" via=":D2_14_0" dir="l" state="m"/>
    <connection from=":D2_14" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_9" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_10" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="0" via=":D2_15_0" dir="l" state="m"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_2" to="D3E3" fromLane="0" toLane="0" via=":D3_12_0" dir="l" state="m"/>
    <connection from=":D3_12" to="D3E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_3" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_4" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_5" to="D3D2" fromLane="0" toLane="0" via=":D3_13_0" dir="l" state="m"/>
    <connection from=":D3_13" to="D3D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_6" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_7" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_8" to="D3C3" fromLane="0" toLane="0" via=":D3_14_0" dir="l" state="m"/>
    <connection from=":D3_14" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_9" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_10" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_11" to="D3D4" fromLane="0" toLane="0" via=":D3_15_0" dir="l" state="m"/>
    <connection from=":D3_15" to="D3D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_2" to="D4E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_3" to="D4top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_4" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_5" to="D4D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_6" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_7" to="D4top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_8" to="D4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_9" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_10" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_11" to="D4top3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_2" to="E0right0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_3" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_4" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_5" to="E0bottom4" fromLane="0" toLane="0" via=":E0_12_0" dir="l" state="m"/>
    <connection from=":E0_12" to="E0bottom4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_6" to="E0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_7" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_8" to="E0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_9" to="E0bottom4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_10" to="E0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_11" to="E0E1" fromLane="0" toLane="0" via=":E0_13_0" dir="l" state="m"/>
    <connection from=":E0_13" to="E0E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_2" to="E1right1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_3" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_4" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_5" to="E1E0" fromLane="0" toLane="0" via=":E1_12_0" dir="l" state="m"/>
    <connection from=":E1_12" to="E1E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_6" to="E1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_7" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_8" to="E1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_9" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_10" to="E1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_11" to="E1E2" fromLane="0" toLane="0" via=":E1_13_0" dir="l" state="m"/>
    <connection from=":E1_13" to="E1E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_2" to="E2right2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_3" to="E2E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_4" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_5" to="E2E1" fromLane="0" toLane="0" via=":E2_12_0" dir="l" state="m"/>
    <connection from=":E2_12" to="E2E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_6" to="E2right2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_7" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_8" to="E2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_9" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_10" to="E2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_11" to="E2E3" fromLane="0" toLane="0" via=":E2_13_0" dir="l" state="m"/>
    <connection from=":E2_13" to="E2E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_2" to="E3right3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_3" to="E3E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_4" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_5" to="E3E2" fromLane="0" toLane="0" via=":E3_12_0" dir="l" state="m"/>
    <connection from=":E3_12" to="E3E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_6" to="E3right3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_7" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_8" to="E3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_9" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_10" to="E3right3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_11" to="E3E4" fromLane="0" toLane="0" via=":E3_13_0" dir="l" state="m"/>
    <connection from=":E3_13" to="E3E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_2" to="E4right4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_3" to="E4top4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_4" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_5" to="E4E3" fromLane="0" toLane="0" via=":E4_12_0" dir="l" state="m"/>
    <connection from=":E4_12" to="E4E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_6" to="E4right4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_7" to="E4top4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_8" to="E4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_9" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_10" to="E4right4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_11" to="E4top4" fromLane="0" toLane="0" via=":E4_13_0" dir="l" state="m"/>
    <connection from=":E4_13" to="E4top4" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
