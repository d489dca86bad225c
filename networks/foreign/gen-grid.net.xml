<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T19:19:34.667842+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="5"/>
        <grid.length value="150"/>
        <grid.attach-length value="80"/>
    </grid_network>

    <output>
        <output-file value="gen-grid.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="13.89"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="true"/>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <pedestrian>
        <sidewalks.guess value="true"/>
        <crossings.guess value="true"/>
    </pedestrian>

    <report>
        <no-warnings value="true"/>
    </report>

    <random_number>
        <seed value="0"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,760.00,760.00" origBoundary="0.00,0.00,760.00,760.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="75.20,90.40 74.85,87.95 73.80,86.20 73.60,86.08"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="75.20,90.40 75.20,69.60"/>
        <lane id=":A0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="78.40,90.40 78.40,69.60"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="78.40,90.40 79.11,85.44"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="73.60,86.08 72.05,85.15 69.60,84.80"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="79.11,85.44 79.15,85.15 81.40,81.40 85.15,79.15 90.40,78.40"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="90.40,84.80 87.95,85.15 86.20,86.20 86.08,86.40"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="90.40,84.80 69.60,84.80"/>
        <lane id=":A0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="90.40,81.60 69.60,81.60"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="90.40,81.60 85.44,80.89"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="86.08,86.40 85.15,87.95 84.80,90.40"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="85.44,80.89 85.15,80.85 81.40,78.60 79.15,74.85 78.40,69.60"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="84.80,69.60 85.15,72.05 86.20,73.80 86.40,73.92"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="84.80,69.60 84.80,90.40"/>
        <lane id=":A0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="81.60,69.60 81.60,90.40"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="81.60,69.60 80.89,74.56"/>
    </edge>
    <edge id=":A0_20" function="internal">
        <lane id=":A0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="86.40,73.92 87.95,74.85 90.40,75.20"/>
    </edge>
    <edge id=":A0_21" function="internal">
        <lane id=":A0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="80.89,74.56 80.85,74.85 78.60,78.60 74.85,80.85 69.60,81.60"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="69.60,75.20 72.05,74.85 73.80,73.80 73.92,73.60"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="69.60,75.20 90.40,75.20"/>
        <lane id=":A0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="69.60,78.40 90.40,78.40"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="69.60,78.40 74.56,79.11"/>
    </edge>
    <edge id=":A0_22" function="internal">
        <lane id=":A0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="73.92,73.60 74.85,72.05 75.20,69.60"/>
    </edge>
    <edge id=":A0_23" function="internal">
        <lane id=":A0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="74.56,79.11 74.85,79.15 78.60,81.40 80.85,85.15 81.60,90.40"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="86.40,88.40 73.60,88.40" outlineShape="86.50,90.40 73.50,90.40 73.49,89.18 73.16,88.18 72.60,87.40 71.82,86.84 71.49,86.73 73.60,86.40 86.40,86.40 88.51,86.73 88.18,86.84 87.40,87.40 86.84,88.18 86.51,89.18"/>
    </edge>
    <edge id=":A0_c1" function="crossing" crossingEdges="A0B0 B0A0">
        <lane id=":A0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="88.40,73.60 88.40,86.40" outlineShape="90.40,73.50 90.40,86.50 89.18,86.51 88.18,86.84 87.40,87.40 86.84,88.18 86.73,88.51 86.40,86.40 86.40,73.60 86.73,71.49 86.84,71.82 87.40,72.60 88.18,73.16 89.18,73.49"/>
    </edge>
    <edge id=":A0_c2" function="crossing" crossingEdges="A0bottom0 bottom0A0">
        <lane id=":A0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="73.60,71.60 86.40,71.60" outlineShape="73.50,69.60 86.50,69.60 86.51,70.82 86.84,71.82 87.40,72.60 88.18,73.16 88.51,73.27 86.40,73.60 73.60,73.60 71.49,73.27 71.82,73.16 72.60,72.60 73.16,71.82 73.49,70.82"/>
    </edge>
    <edge id=":A0_c3" function="crossing" crossingEdges="A0left0 left0A0">
        <lane id=":A0_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="71.60,86.40 71.60,73.60" outlineShape="69.60,86.50 69.60,73.50 70.82,73.49 71.82,73.16 72.60,72.60 73.16,71.82 73.27,71.49 73.60,73.60 73.60,86.40 73.27,88.51 73.16,88.18 72.60,87.40 71.82,86.84 70.82,86.51"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="69.60,86.40 69.60,88.40 71.60,90.40 73.60,90.40 73.49,89.18 73.16,88.18 72.60,87.40 71.82,86.84 70.82,86.51"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="86.40,90.40 88.40,90.40 90.40,88.40 90.40,86.40 89.18,86.51 88.18,86.84 87.40,87.40 86.84,88.18 86.51,89.18"/>
    </edge>
    <edge id=":A0_w2" function="walkingarea">
        <lane id=":A0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="90.40,73.60 90.40,71.60 88.40,69.60 86.40,69.60 86.51,70.82 86.84,71.82 87.40,72.60 88.18,73.16 89.18,73.49"/>
    </edge>
    <edge id=":A0_w3" function="walkingarea">
        <lane id=":A0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="73.60,69.60 71.60,69.60 69.60,71.60 69.60,73.60 70.82,73.49 71.82,73.16 72.60,72.60 73.16,71.82 73.49,70.82"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="75.20,240.40 74.85,237.95 73.80,236.20 73.60,236.08"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="75.20,240.40 75.20,219.60"/>
        <lane id=":A1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="78.40,240.40 78.40,219.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="78.40,240.40 79.11,235.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="73.60,236.08 72.05,235.15 69.60,234.80"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="79.11,235.44 79.15,235.15 81.40,231.40 85.15,229.15 90.40,228.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="90.40,234.80 87.95,235.15 86.20,236.20 86.08,236.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="90.40,234.80 69.60,234.80"/>
        <lane id=":A1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="90.40,231.60 69.60,231.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="90.40,231.60 85.44,230.89"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="86.08,236.40 85.15,237.95 84.80,240.40"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="85.44,230.89 85.15,230.85 81.40,228.60 79.15,224.85 78.40,219.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="84.80,219.60 85.15,222.05 86.20,223.80 86.40,223.92"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="84.80,219.60 84.80,240.40"/>
        <lane id=":A1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="81.60,219.60 81.60,240.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="81.60,219.60 80.89,224.56"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="86.40,223.92 87.95,224.85 90.40,225.20"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="80.89,224.56 80.85,224.85 78.60,228.60 74.85,230.85 69.60,231.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="69.60,225.20 72.05,224.85 73.80,223.80 73.92,223.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="69.60,225.20 90.40,225.20"/>
        <lane id=":A1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="69.60,228.40 90.40,228.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="69.60,228.40 74.56,229.11"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="73.92,223.60 74.85,222.05 75.20,219.60"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="74.56,229.11 74.85,229.15 78.60,231.40 80.85,235.15 81.60,240.40"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="86.40,238.40 73.60,238.40" outlineShape="86.50,240.40 73.50,240.40 73.49,239.18 73.16,238.18 72.60,237.40 71.82,236.84 71.49,236.73 73.60,236.40 86.40,236.40 88.51,236.73 88.18,236.84 87.40,237.40 86.84,238.18 86.51,239.18"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="88.40,223.60 88.40,236.40" outlineShape="90.40,223.50 90.40,236.50 86.40,240.40 88.40,240.40 90.40,238.40 90.40,236.40 86.40,240.40 86.40,219.60 86.51,220.82 86.84,221.82 87.40,222.60 88.18,223.16 89.18,223.49"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="73.60,221.60 86.40,221.60" outlineShape="73.50,219.60 86.50,219.60 86.51,220.82 86.84,221.82 87.40,222.60 88.18,223.16 88.51,223.27 86.40,223.60 73.60,223.60 71.49,223.27 71.82,223.16 72.60,222.60 73.16,221.82 73.49,220.82"/>
    </edge>
    <edge id=":A1_c3" function="crossing" crossingEdges="A1left1 left1A1">
        <lane id=":A1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="71.60,236.40 71.60,223.60" outlineShape="69.60,236.50 69.60,223.50 73.60,219.60 71.60,219.60 69.60,221.60 69.60,223.60 73.60,219.60 73.60,240.40 73.49,239.18 73.16,238.18 72.60,237.40 71.82,236.84 70.82,236.51"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="69.60,236.40 69.60,238.40 71.60,240.40 73.60,240.40 73.49,239.18 73.16,238.18 72.60,237.40 71.82,236.84 70.82,236.51"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="86.40,240.40 88.40,240.40 90.40,238.40 90.40,236.40 89.18,236.51 88.18,236.84 87.40,237.40 86.84,238.18 86.51,239.18"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="90.40,223.60 90.40,221.60 88.40,219.60 86.40,219.60 86.51,220.82 86.84,221.82 87.40,222.60 88.18,223.16 89.18,223.49"/>
    </edge>
    <edge id=":A1_w3" function="walkingarea">
        <lane id=":A1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="73.60,219.60 71.60,219.60 69.60,221.60 69.60,223.60 70.82,223.49 71.82,223.16 72.60,222.60 73.16,221.82 73.49,220.82"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="75.20,390.40 74.85,387.95 73.80,386.20 73.60,386.08"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="75.20,390.40 75.20,369.60"/>
        <lane id=":A2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="78.40,390.40 78.40,369.60"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="78.40,390.40 79.11,385.44"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="73.60,386.08 72.05,385.15 69.60,384.80"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="79.11,385.44 79.15,385.15 81.40,381.40 85.15,379.15 90.40,378.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="90.40,384.80 87.95,385.15 86.20,386.20 86.08,386.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="90.40,384.80 69.60,384.80"/>
        <lane id=":A2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="90.40,381.60 69.60,381.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="90.40,381.60 85.44,380.89"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="86.08,386.40 85.15,387.95 84.80,390.40"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="85.44,380.89 85.15,380.85 81.40,378.60 79.15,374.85 78.40,369.60"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="84.80,369.60 85.15,372.05 86.20,373.80 86.40,373.92"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="84.80,369.60 84.80,390.40"/>
        <lane id=":A2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="81.60,369.60 81.60,390.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="81.60,369.60 80.89,374.56"/>
    </edge>
    <edge id=":A2_20" function="internal">
        <lane id=":A2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="86.40,373.92 87.95,374.85 90.40,375.20"/>
    </edge>
    <edge id=":A2_21" function="internal">
        <lane id=":A2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="80.89,374.56 80.85,374.85 78.60,378.60 74.85,380.85 69.60,381.60"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="69.60,375.20 72.05,374.85 73.80,373.80 73.92,373.60"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="69.60,375.20 90.40,375.20"/>
        <lane id=":A2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="69.60,378.40 90.40,378.40"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="69.60,378.40 74.56,379.11"/>
    </edge>
    <edge id=":A2_22" function="internal">
        <lane id=":A2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="73.92,373.60 74.85,372.05 75.20,369.60"/>
    </edge>
    <edge id=":A2_23" function="internal">
        <lane id=":A2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="74.56,379.11 74.85,379.15 78.60,381.40 80.85,385.15 81.60,390.40"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2A3 A3A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="86.40,388.40 73.60,388.40" outlineShape="86.50,390.40 73.50,390.40 73.49,389.18 73.16,388.18 72.60,387.40 71.82,386.84 71.49,386.73 73.60,386.40 86.40,386.40 88.51,386.73 88.18,386.84 87.40,387.40 86.84,388.18 86.51,389.18"/>
    </edge>
    <edge id=":A2_c1" function="crossing" crossingEdges="A2B2 B2A2">
        <lane id=":A2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="88.40,373.60 88.40,386.40" outlineShape="90.40,373.60 90.40,386.40 86.40,390.40 88.40,390.40 90.40,388.40 90.40,386.40 86.40,390.40 86.40,369.60 86.51,370.82 86.84,371.82 87.40,372.60 88.18,373.16 89.18,373.49"/>
    </edge>
    <edge id=":A2_c2" function="crossing" crossingEdges="A2A1 A1A2">
        <lane id=":A2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="73.60,371.60 86.40,371.60" outlineShape="73.50,369.60 86.50,369.60 86.51,370.82 86.84,371.82 87.40,372.60 88.18,373.16 88.51,373.27 86.40,373.60 73.60,373.60 71.49,373.27 71.82,373.16 72.60,372.60 73.16,371.82 73.49,370.82"/>
    </edge>
    <edge id=":A2_c3" function="crossing" crossingEdges="A2left2 left2A2">
        <lane id=":A2_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="71.60,386.40 71.60,373.60" outlineShape="69.60,386.40 69.60,373.60 73.60,369.60 71.60,369.60 69.60,371.60 69.60,373.60 73.60,369.60 73.60,390.40 73.49,389.18 73.16,388.18 72.60,387.40 71.82,386.84 70.82,386.51"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="69.60,386.40 69.60,388.40 71.60,390.40 73.60,390.40 73.49,389.18 73.16,388.18 72.60,387.40 71.82,386.84 70.82,386.51"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="86.40,390.40 88.40,390.40 90.40,388.40 90.40,386.40 89.18,386.51 88.18,386.84 87.40,387.40 86.84,388.18 86.51,389.18"/>
    </edge>
    <edge id=":A2_w2" function="walkingarea">
        <lane id=":A2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="90.40,373.60 90.40,371.60 88.40,369.60 86.40,369.60 86.51,370.82 86.84,371.82 87.40,372.60 88.18,373.16 89.18,373.49"/>
    </edge>
    <edge id=":A2_w3" function="walkingarea">
        <lane id=":A2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="73.60,369.60 71.60,369.60 69.60,371.60 69.60,373.60 70.82,373.49 71.82,373.16 72.60,372.60 73.16,371.82 73.49,370.82"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="75.20,540.40 74.85,537.95 73.80,536.20 73.60,536.08"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="75.20,540.40 75.20,519.60"/>
        <lane id=":A3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="78.40,540.40 78.40,519.60"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="78.40,540.40 79.11,535.44"/>
    </edge>
    <edge id=":A3_16" function="internal">
        <lane id=":A3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="73.60,536.08 72.05,535.15 69.60,534.80"/>
    </edge>
    <edge id=":A3_17" function="internal">
        <lane id=":A3_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="79.11,535.44 79.15,535.15 81.40,531.40 85.15,529.15 90.40,528.40"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="90.40,534.80 87.95,535.15 86.20,536.20 86.08,536.40"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="90.40,534.80 69.60,534.80"/>
        <lane id=":A3_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="90.40,531.60 69.60,531.60"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="90.40,531.60 85.44,530.89"/>
    </edge>
    <edge id=":A3_18" function="internal">
        <lane id=":A3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="86.08,536.40 85.15,537.95 84.80,540.40"/>
    </edge>
    <edge id=":A3_19" function="internal">
        <lane id=":A3_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="85.44,530.89 85.15,530.85 81.40,528.60 79.15,524.85 78.40,519.60"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="84.80,519.60 85.15,522.05 86.20,523.80 86.40,523.92"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="84.80,519.60 84.80,540.40"/>
        <lane id=":A3_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="81.60,519.60 81.60,540.40"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="81.60,519.60 80.89,524.56"/>
    </edge>
    <edge id=":A3_20" function="internal">
        <lane id=":A3_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="86.40,523.92 87.95,524.85 90.40,525.20"/>
    </edge>
    <edge id=":A3_21" function="internal">
        <lane id=":A3_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="80.89,524.56 80.85,524.85 78.60,528.60 74.85,530.85 69.60,531.60"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="69.60,525.20 72.05,524.85 73.80,523.80 73.92,523.60"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="69.60,525.20 90.40,525.20"/>
        <lane id=":A3_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="69.60,528.40 90.40,528.40"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="69.60,528.40 74.56,529.11"/>
    </edge>
    <edge id=":A3_22" function="internal">
        <lane id=":A3_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="73.92,523.60 74.85,522.05 75.20,519.60"/>
    </edge>
    <edge id=":A3_23" function="internal">
        <lane id=":A3_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="74.56,529.11 74.85,529.15 78.60,531.40 80.85,535.15 81.60,540.40"/>
    </edge>
    <edge id=":A3_c0" function="crossing" crossingEdges="A3A4 A4A3">
        <lane id=":A3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="86.40,538.40 73.60,538.40" outlineShape="86.50,540.40 73.50,540.40 73.49,539.18 73.16,538.18 72.60,537.40 71.82,536.84 71.49,536.73 73.60,536.40 86.40,536.40 88.51,536.73 88.18,536.84 87.40,537.40 86.84,538.18 86.51,539.18"/>
    </edge>
    <edge id=":A3_c1" function="crossing" crossingEdges="A3B3 B3A3">
        <lane id=":A3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="88.40,523.60 88.40,536.40" outlineShape="90.40,523.60 90.40,536.40 86.40,540.40 88.40,540.40 90.40,538.40 90.40,536.40 86.40,540.40 86.40,519.60 86.51,520.82 86.84,521.82 87.40,522.60 88.18,523.16 89.18,523.49"/>
    </edge>
    <edge id=":A3_c2" function="crossing" crossingEdges="A3A2 A2A3">
        <lane id=":A3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="73.60,521.60 86.40,521.60" outlineShape="73.50,519.60 86.50,519.60 86.51,520.82 86.84,521.82 87.40,522.60 88.18,523.16 88.51,523.27 86.40,523.60 73.60,523.60 71.49,523.27 71.82,523.16 72.60,522.60 73.16,521.82 73.49,520.82"/>
    </edge>
    <edge id=":A3_c3" function="crossing" crossingEdges="A3left3 left3A3">
        <lane id=":A3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="71.60,536.40 71.60,523.60" outlineShape="69.60,536.40 69.60,523.60 73.60,519.60 71.60,519.60 69.60,521.60 69.60,523.60 73.60,519.60 73.60,540.40 73.49,539.18 73.16,538.18 72.60,537.40 71.82,536.84 70.82,536.51"/>
    </edge>
    <edge id=":A3_w0" function="walkingarea">
        <lane id=":A3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="69.60,536.40 69.60,538.40 71.60,540.40 73.60,540.40 73.49,539.18 73.16,538.18 72.60,537.40 71.82,536.84 70.82,536.51"/>
    </edge>
    <edge id=":A3_w1" function="walkingarea">
        <lane id=":A3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="86.40,540.40 88.40,540.40 90.40,538.40 90.40,536.40 89.18,536.51 88.18,536.84 87.40,537.40 86.84,538.18 86.51,539.18"/>
    </edge>
    <edge id=":A3_w2" function="walkingarea">
        <lane id=":A3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="90.40,523.60 90.40,521.60 88.40,519.60 86.40,519.60 86.51,520.82 86.84,521.82 87.40,522.60 88.18,523.16 89.18,523.49"/>
    </edge>
    <edge id=":A3_w3" function="walkingarea">
        <lane id=":A3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="73.60,519.60 71.60,519.60 69.60,521.60 69.60,523.60 70.82,523.49 71.82,523.16 72.60,522.60 73.16,521.82 73.49,520.82"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="75.20,690.40 74.85,687.95 73.80,686.20 73.60,686.08"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="75.20,690.40 75.20,669.60"/>
        <lane id=":A4_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="78.40,690.40 78.40,669.60"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="78.40,690.40 79.11,685.44"/>
    </edge>
    <edge id=":A4_16" function="internal">
        <lane id=":A4_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="73.60,686.08 72.05,685.15 69.60,684.80"/>
    </edge>
    <edge id=":A4_17" function="internal">
        <lane id=":A4_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="79.11,685.44 79.15,685.15 81.40,681.40 85.15,679.15 90.40,678.40"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="90.40,684.80 87.95,685.15 86.20,686.20 86.08,686.40"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="90.40,684.80 69.60,684.80"/>
        <lane id=":A4_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="90.40,681.60 69.60,681.60"/>
    </edge>
    <edge id=":A4_7" function="internal">
        <lane id=":A4_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="90.40,681.60 85.44,680.89"/>
    </edge>
    <edge id=":A4_18" function="internal">
        <lane id=":A4_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="86.08,686.40 85.15,687.95 84.80,690.40"/>
    </edge>
    <edge id=":A4_19" function="internal">
        <lane id=":A4_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="85.44,680.89 85.15,680.85 81.40,678.60 79.15,674.85 78.40,669.60"/>
    </edge>
    <edge id=":A4_8" function="internal">
        <lane id=":A4_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="84.80,669.60 85.15,672.05 86.20,673.80 86.40,673.92"/>
    </edge>
    <edge id=":A4_9" function="internal">
        <lane id=":A4_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="84.80,669.60 84.80,690.40"/>
        <lane id=":A4_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="81.60,669.60 81.60,690.40"/>
    </edge>
    <edge id=":A4_11" function="internal">
        <lane id=":A4_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="81.60,669.60 80.89,674.56"/>
    </edge>
    <edge id=":A4_20" function="internal">
        <lane id=":A4_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="86.40,673.92 87.95,674.85 90.40,675.20"/>
    </edge>
    <edge id=":A4_21" function="internal">
        <lane id=":A4_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="80.89,674.56 80.85,674.85 78.60,678.60 74.85,680.85 69.60,681.60"/>
    </edge>
    <edge id=":A4_12" function="internal">
        <lane id=":A4_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="69.60,675.20 72.05,674.85 73.80,673.80 73.92,673.60"/>
    </edge>
    <edge id=":A4_13" function="internal">
        <lane id=":A4_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="69.60,675.20 90.40,675.20"/>
        <lane id=":A4_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="69.60,678.40 90.40,678.40"/>
    </edge>
    <edge id=":A4_15" function="internal">
        <lane id=":A4_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="69.60,678.40 74.56,679.11"/>
    </edge>
    <edge id=":A4_22" function="internal">
        <lane id=":A4_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="73.92,673.60 74.85,672.05 75.20,669.60"/>
    </edge>
    <edge id=":A4_23" function="internal">
        <lane id=":A4_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="74.56,679.11 74.85,679.15 78.60,681.40 80.85,685.15 81.60,690.40"/>
    </edge>
    <edge id=":A4_c0" function="crossing" crossingEdges="A4top0 top0A4">
        <lane id=":A4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="86.40,688.40 73.60,688.40" outlineShape="86.50,690.40 73.50,690.40 73.49,689.18 73.16,688.18 72.60,687.40 71.82,686.84 71.49,686.73 73.60,686.40 86.40,686.40 88.51,686.73 88.18,686.84 87.40,687.40 86.84,688.18 86.51,689.18"/>
    </edge>
    <edge id=":A4_c1" function="crossing" crossingEdges="A4B4 B4A4">
        <lane id=":A4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="88.40,673.60 88.40,686.40" outlineShape="90.40,673.60 90.40,686.40 86.40,690.40 88.40,690.40 90.40,688.40 90.40,686.40 86.40,690.40 86.40,669.60 86.51,670.82 86.84,671.82 87.40,672.60 88.18,673.16 89.18,673.49"/>
    </edge>
    <edge id=":A4_c2" function="crossing" crossingEdges="A4A3 A3A4">
        <lane id=":A4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="73.60,671.60 86.40,671.60" outlineShape="73.50,669.60 86.50,669.60 86.51,670.82 86.84,671.82 87.40,672.60 88.18,673.16 88.51,673.27 86.40,673.60 73.60,673.60 71.49,673.27 71.82,673.16 72.60,672.60 73.16,671.82 73.49,670.82"/>
    </edge>
    <edge id=":A4_c3" function="crossing" crossingEdges="A4left4 left4A4">
        <lane id=":A4_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="71.60,686.40 71.60,673.60" outlineShape="69.60,686.40 69.60,673.60 73.60,669.60 71.60,669.60 69.60,671.60 69.60,673.60 73.60,669.60 73.60,690.40 73.49,689.18 73.16,688.18 72.60,687.40 71.82,686.84 70.82,686.51"/>
    </edge>
    <edge id=":A4_w0" function="walkingarea">
        <lane id=":A4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="69.60,686.40 69.60,688.40 71.60,690.40 73.60,690.40 73.49,689.18 73.16,688.18 72.60,687.40 71.82,686.84 70.82,686.51"/>
    </edge>
    <edge id=":A4_w1" function="walkingarea">
        <lane id=":A4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="86.40,690.40 88.40,690.40 90.40,688.40 90.40,686.40 89.18,686.51 88.18,686.84 87.40,687.40 86.84,688.18 86.51,689.18"/>
    </edge>
    <edge id=":A4_w2" function="walkingarea">
        <lane id=":A4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="90.40,673.60 90.40,671.60 88.40,669.60 86.40,669.60 86.51,670.82 86.84,671.82 87.40,672.60 88.18,673.16 89.18,673.49"/>
    </edge>
    <edge id=":A4_w3" function="walkingarea">
        <lane id=":A4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="73.60,669.60 71.60,669.60 69.60,671.60 69.60,673.60 70.82,673.49 71.82,673.16 72.60,672.60 73.16,671.82 73.49,670.82"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="225.20,90.40 224.85,87.95 223.80,86.20 223.60,86.08"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="225.20,90.40 225.20,69.60"/>
        <lane id=":B0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="228.40,90.40 228.40,69.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="228.40,90.40 229.11,85.44"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="223.60,86.08 222.05,85.15 219.60,84.80"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="229.11,85.44 229.15,85.15 231.40,81.40 235.15,79.15 240.40,78.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="240.40,84.80 237.95,85.15 236.20,86.20 236.08,86.40"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="240.40,84.80 219.60,84.80"/>
        <lane id=":B0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="240.40,81.60 219.60,81.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="240.40,81.60 235.44,80.89"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="236.08,86.40 235.15,87.95 234.80,90.40"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="235.44,80.89 235.15,80.85 231.40,78.60 229.15,74.85 228.40,69.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="234.80,69.60 235.15,72.05 236.20,73.80 236.40,73.92"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="234.80,69.60 234.80,90.40"/>
        <lane id=":B0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="231.60,69.60 231.60,90.40"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="231.60,69.60 230.89,74.56"/>
    </edge>
    <edge id=":B0_20" function="internal">
        <lane id=":B0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="236.40,73.92 237.95,74.85 240.40,75.20"/>
    </edge>
    <edge id=":B0_21" function="internal">
        <lane id=":B0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="230.89,74.56 230.85,74.85 228.60,78.60 224.85,80.85 219.60,81.60"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="219.60,75.20 222.05,74.85 223.80,73.80 223.92,73.60"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="219.60,75.20 240.40,75.20"/>
        <lane id=":B0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="219.60,78.40 240.40,78.40"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="219.60,78.40 224.56,79.11"/>
    </edge>
    <edge id=":B0_22" function="internal">
        <lane id=":B0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="223.92,73.60 224.85,72.05 225.20,69.60"/>
    </edge>
    <edge id=":B0_23" function="internal">
        <lane id=":B0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="224.56,79.11 224.85,79.15 228.60,81.40 230.85,85.15 231.60,90.40"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="236.40,88.40 223.60,88.40" outlineShape="236.50,90.40 223.50,90.40 219.60,86.40 219.60,88.40 221.60,90.40 223.60,90.40 219.60,86.40 240.40,86.40 239.18,86.51 238.18,86.84 237.40,87.40 236.84,88.18 236.51,89.18"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="238.40,73.60 238.40,86.40" outlineShape="240.40,73.50 240.40,86.50 239.18,86.51 238.18,86.84 237.40,87.40 236.84,88.18 236.73,88.51 236.40,86.40 236.40,73.60 236.73,71.49 236.84,71.82 237.40,72.60 238.18,73.16 239.18,73.49"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0bottom1 bottom1B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="223.60,71.60 236.40,71.60" outlineShape="223.50,69.60 236.50,69.60 240.40,73.60 240.40,71.60 238.40,69.60 236.40,69.60 240.40,73.60 219.60,73.60 220.82,73.49 221.82,73.16 222.60,72.60 223.16,71.82 223.49,70.82"/>
    </edge>
    <edge id=":B0_c3" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="221.60,86.40 221.60,73.60" outlineShape="219.60,86.50 219.60,73.50 220.82,73.49 221.82,73.16 222.60,72.60 223.16,71.82 223.27,71.49 223.60,73.60 223.60,86.40 223.27,88.51 223.16,88.18 222.60,87.40 221.82,86.84 220.82,86.51"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="219.60,86.40 219.60,88.40 221.60,90.40 223.60,90.40 223.49,89.18 223.16,88.18 222.60,87.40 221.82,86.84 220.82,86.51"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="236.40,90.40 238.40,90.40 240.40,88.40 240.40,86.40 239.18,86.51 238.18,86.84 237.40,87.40 236.84,88.18 236.51,89.18"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="240.40,73.60 240.40,71.60 238.40,69.60 236.40,69.60 236.51,70.82 236.84,71.82 237.40,72.60 238.18,73.16 239.18,73.49"/>
    </edge>
    <edge id=":B0_w3" function="walkingarea">
        <lane id=":B0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="223.60,69.60 221.60,69.60 219.60,71.60 219.60,73.60 220.82,73.49 221.82,73.16 222.60,72.60 223.16,71.82 223.49,70.82"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="225.20,240.40 224.85,237.95 223.80,236.20 223.60,236.08"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="225.20,240.40 225.20,219.60"/>
        <lane id=":B1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="228.40,240.40 228.40,219.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="228.40,240.40 229.11,235.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="223.60,236.08 222.05,235.15 219.60,234.80"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="229.11,235.44 229.15,235.15 231.40,231.40 235.15,229.15 240.40,228.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="240.40,234.80 237.95,235.15 236.20,236.20 236.08,236.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="240.40,234.80 219.60,234.80"/>
        <lane id=":B1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="240.40,231.60 219.60,231.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="240.40,231.60 235.44,230.89"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="236.08,236.40 235.15,237.95 234.80,240.40"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="235.44,230.89 235.15,230.85 231.40,228.60 229.15,224.85 228.40,219.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="234.80,219.60 235.15,222.05 236.20,223.80 236.40,223.92"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="234.80,219.60 234.80,240.40"/>
        <lane id=":B1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="231.60,219.60 231.60,240.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="231.60,219.60 230.89,224.56"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="236.40,223.92 237.95,224.85 240.40,225.20"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="230.89,224.56 230.85,224.85 228.60,228.60 224.85,230.85 219.60,231.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="219.60,225.20 222.05,224.85 223.80,223.80 223.92,223.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="219.60,225.20 240.40,225.20"/>
        <lane id=":B1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="219.60,228.40 240.40,228.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="219.60,228.40 224.56,229.11"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="223.92,223.60 224.85,222.05 225.20,219.60"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="224.56,229.11 224.85,229.15 228.60,231.40 230.85,235.15 231.60,240.40"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="236.40,238.40 223.60,238.40" outlineShape="236.50,240.40 223.50,240.40 219.60,236.40 219.60,238.40 221.60,240.40 223.60,240.40 219.60,236.40 240.40,236.40 239.18,236.51 238.18,236.84 237.40,237.40 236.84,238.18 236.51,239.18"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="238.40,223.60 238.40,236.40" outlineShape="240.40,223.50 240.40,236.50 236.40,240.40 238.40,240.40 240.40,238.40 240.40,236.40 236.40,240.40 236.40,219.60 236.51,220.82 236.84,221.82 237.40,222.60 238.18,223.16 239.18,223.49"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="223.60,221.60 236.40,221.60" outlineShape="223.50,219.60 236.50,219.60 240.40,223.60 240.40,221.60 238.40,219.60 236.40,219.60 240.40,223.60 219.60,223.60 220.82,223.49 221.82,223.16 222.60,222.60 223.16,221.82 223.49,220.82"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="221.60,236.40 221.60,223.60" outlineShape="219.60,236.50 219.60,223.50 223.60,219.60 221.60,219.60 219.60,221.60 219.60,223.60 223.60,219.60 223.60,240.40 223.49,239.18 223.16,238.18 222.60,237.40 221.82,236.84 220.82,236.51"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="219.60,236.40 219.60,238.40 221.60,240.40 223.60,240.40 223.49,239.18 223.16,238.18 222.60,237.40 221.82,236.84 220.82,236.51"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="236.40,240.40 238.40,240.40 240.40,238.40 240.40,236.40 239.18,236.51 238.18,236.84 237.40,237.40 236.84,238.18 236.51,239.18"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="240.40,223.60 240.40,221.60 238.40,219.60 236.40,219.60 236.51,220.82 236.84,221.82 237.40,222.60 238.18,223.16 239.18,223.49"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="223.60,219.60 221.60,219.60 219.60,221.60 219.60,223.60 220.82,223.49 221.82,223.16 222.60,222.60 223.16,221.82 223.49,220.82"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="225.20,390.40 224.85,387.95 223.80,386.20 223.60,386.08"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="225.20,390.40 225.20,369.60"/>
        <lane id=":B2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="228.40,390.40 228.40,369.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="228.40,390.40 229.11,385.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="223.60,386.08 222.05,385.15 219.60,384.80"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="229.11,385.44 229.15,385.15 231.40,381.40 235.15,379.15 240.40,378.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="240.40,384.80 237.95,385.15 236.20,386.20 236.08,386.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="240.40,384.80 219.60,384.80"/>
        <lane id=":B2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="240.40,381.60 219.60,381.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="240.40,381.60 235.44,380.89"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="236.08,386.40 235.15,387.95 234.80,390.40"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="235.44,380.89 235.15,380.85 231.40,378.60 229.15,374.85 228.40,369.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="234.80,369.60 235.15,372.05 236.20,373.80 236.40,373.92"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="234.80,369.60 234.80,390.40"/>
        <lane id=":B2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="231.60,369.60 231.60,390.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="231.60,369.60 230.89,374.56"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="236.40,373.92 237.95,374.85 240.40,375.20"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="230.89,374.56 230.85,374.85 228.60,378.60 224.85,380.85 219.60,381.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="219.60,375.20 222.05,374.85 223.80,373.80 223.92,373.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="219.60,375.20 240.40,375.20"/>
        <lane id=":B2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="219.60,378.40 240.40,378.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="219.60,378.40 224.56,379.11"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="223.92,373.60 224.85,372.05 225.20,369.60"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="224.56,379.11 224.85,379.15 228.60,381.40 230.85,385.15 231.60,390.40"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="236.40,388.40 223.60,388.40" outlineShape="236.50,390.40 223.50,390.40 219.60,386.40 219.60,388.40 221.60,390.40 223.60,390.40 219.60,386.40 240.40,386.40 239.18,386.51 238.18,386.84 237.40,387.40 236.84,388.18 236.51,389.18"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="238.40,373.60 238.40,386.40" outlineShape="240.40,373.60 240.40,386.40 236.40,390.40 238.40,390.40 240.40,388.40 240.40,386.40 236.40,390.40 236.40,369.60 236.51,370.82 236.84,371.82 237.40,372.60 238.18,373.16 239.18,373.49"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="223.60,371.60 236.40,371.60" outlineShape="223.50,369.60 236.50,369.60 240.40,373.60 240.40,371.60 238.40,369.60 236.40,369.60 240.40,373.60 219.60,373.60 220.82,373.49 221.82,373.16 222.60,372.60 223.16,371.82 223.49,370.82"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="221.60,386.40 221.60,373.60" outlineShape="219.60,386.40 219.60,373.60 223.60,369.60 221.60,369.60 219.60,371.60 219.60,373.60 223.60,369.60 223.60,390.40 223.49,389.18 223.16,388.18 222.60,387.40 221.82,386.84 220.82,386.51"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="219.60,386.40 219.60,388.40 221.60,390.40 223.60,390.40 223.49,389.18 223.16,388.18 222.60,387.40 221.82,386.84 220.82,386.51"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="236.40,390.40 238.40,390.40 240.40,388.40 240.40,386.40 239.18,386.51 238.18,386.84 237.40,387.40 236.84,388.18 236.51,389.18"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="240.40,373.60 240.40,371.60 238.40,369.60 236.40,369.60 236.51,370.82 236.84,371.82 237.40,372.60 238.18,373.16 239.18,373.49"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="223.60,369.60 221.60,369.60 219.60,371.60 219.60,373.60 220.82,373.49 221.82,373.16 222.60,372.60 223.16,371.82 223.49,370.82"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="225.20,540.40 224.85,537.95 223.80,536.20 223.60,536.08"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="225.20,540.40 225.20,519.60"/>
        <lane id=":B3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="228.40,540.40 228.40,519.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="228.40,540.40 229.11,535.44"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="223.60,536.08 222.05,535.15 219.60,534.80"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="229.11,535.44 229.15,535.15 231.40,531.40 235.15,529.15 240.40,528.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="240.40,534.80 237.95,535.15 236.20,536.20 236.08,536.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="240.40,534.80 219.60,534.80"/>
        <lane id=":B3_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="240.40,531.60 219.60,531.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="240.40,531.60 235.44,530.89"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="236.08,536.40 235.15,537.95 234.80,540.40"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="235.44,530.89 235.15,530.85 231.40,528.60 229.15,524.85 228.40,519.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="234.80,519.60 235.15,522.05 236.20,523.80 236.40,523.92"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="234.80,519.60 234.80,540.40"/>
        <lane id=":B3_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="231.60,519.60 231.60,540.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="231.60,519.60 230.89,524.56"/>
    </edge>
    <edge id=":B3_20" function="internal">
        <lane id=":B3_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="236.40,523.92 237.95,524.85 240.40,525.20"/>
    </edge>
    <edge id=":B3_21" function="internal">
        <lane id=":B3_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="230.89,524.56 230.85,524.85 228.60,528.60 224.85,530.85 219.60,531.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="219.60,525.20 222.05,524.85 223.80,523.80 223.92,523.60"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="219.60,525.20 240.40,525.20"/>
        <lane id=":B3_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="219.60,528.40 240.40,528.40"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="219.60,528.40 224.56,529.11"/>
    </edge>
    <edge id=":B3_22" function="internal">
        <lane id=":B3_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="223.92,523.60 224.85,522.05 225.20,519.60"/>
    </edge>
    <edge id=":B3_23" function="internal">
        <lane id=":B3_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="224.56,529.11 224.85,529.15 228.60,531.40 230.85,535.15 231.60,540.40"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3B4 B4B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="236.40,538.40 223.60,538.40" outlineShape="236.50,540.40 223.50,540.40 219.60,536.40 219.60,538.40 221.60,540.40 223.60,540.40 219.60,536.40 240.40,536.40 239.18,536.51 238.18,536.84 237.40,537.40 236.84,538.18 236.51,539.18"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="238.40,523.60 238.40,536.40" outlineShape="240.40,523.60 240.40,536.40 236.40,540.40 238.40,540.40 240.40,538.40 240.40,536.40 236.40,540.40 236.40,519.60 236.51,520.82 236.84,521.82 237.40,522.60 238.18,523.16 239.18,523.49"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="223.60,521.60 236.40,521.60" outlineShape="223.50,519.60 236.50,519.60 240.40,523.60 240.40,521.60 238.40,519.60 236.40,519.60 240.40,523.60 219.60,523.60 220.82,523.49 221.82,523.16 222.60,522.60 223.16,521.82 223.49,520.82"/>
    </edge>
    <edge id=":B3_c3" function="crossing" crossingEdges="B3A3 A3B3">
        <lane id=":B3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="221.60,536.40 221.60,523.60" outlineShape="219.60,536.40 219.60,523.60 223.60,519.60 221.60,519.60 219.60,521.60 219.60,523.60 223.60,519.60 223.60,540.40 223.49,539.18 223.16,538.18 222.60,537.40 221.82,536.84 220.82,536.51"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="219.60,536.40 219.60,538.40 221.60,540.40 223.60,540.40 223.49,539.18 223.16,538.18 222.60,537.40 221.82,536.84 220.82,536.51"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="236.40,540.40 238.40,540.40 240.40,538.40 240.40,536.40 239.18,536.51 238.18,536.84 237.40,537.40 236.84,538.18 236.51,539.18"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="240.40,523.60 240.40,521.60 238.40,519.60 236.40,519.60 236.51,520.82 236.84,521.82 237.40,522.60 238.18,523.16 239.18,523.49"/>
    </edge>
    <edge id=":B3_w3" function="walkingarea">
        <lane id=":B3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="223.60,519.60 221.60,519.60 219.60,521.60 219.60,523.60 220.82,523.49 221.82,523.16 222.60,522.60 223.16,521.82 223.49,520.82"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="225.20,690.40 224.85,687.95 223.80,686.20 223.60,686.08"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="225.20,690.40 225.20,669.60"/>
        <lane id=":B4_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="228.40,690.40 228.40,669.60"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="228.40,690.40 229.11,685.44"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="223.60,686.08 222.05,685.15 219.60,684.80"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="229.11,685.44 229.15,685.15 231.40,681.40 235.15,679.15 240.40,678.40"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="240.40,684.80 237.95,685.15 236.20,686.20 236.08,686.40"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="240.40,684.80 219.60,684.80"/>
        <lane id=":B4_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="240.40,681.60 219.60,681.60"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="240.40,681.60 235.44,680.89"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="236.08,686.40 235.15,687.95 234.80,690.40"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="235.44,680.89 235.15,680.85 231.40,678.60 229.15,674.85 228.40,669.60"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="234.80,669.60 235.15,672.05 236.20,673.80 236.40,673.92"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="234.80,669.60 234.80,690.40"/>
        <lane id=":B4_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="231.60,669.60 231.60,690.40"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="231.60,669.60 230.89,674.56"/>
    </edge>
    <edge id=":B4_20" function="internal">
        <lane id=":B4_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="236.40,673.92 237.95,674.85 240.40,675.20"/>
    </edge>
    <edge id=":B4_21" function="internal">
        <lane id=":B4_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="230.89,674.56 230.85,674.85 228.60,678.60 224.85,680.85 219.60,681.60"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="219.60,675.20 222.05,674.85 223.80,673.80 223.92,673.60"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="219.60,675.20 240.40,675.20"/>
        <lane id=":B4_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="219.60,678.40 240.40,678.40"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="219.60,678.40 224.56,679.11"/>
    </edge>
    <edge id=":B4_22" function="internal">
        <lane id=":B4_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="223.92,673.60 224.85,672.05 225.20,669.60"/>
    </edge>
    <edge id=":B4_23" function="internal">
        <lane id=":B4_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="224.56,679.11 224.85,679.15 228.60,681.40 230.85,685.15 231.60,690.40"/>
    </edge>
    <edge id=":B4_c0" function="crossing" crossingEdges="B4top1 top1B4">
        <lane id=":B4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="236.40,688.40 223.60,688.40" outlineShape="236.50,690.40 223.50,690.40 219.60,686.40 219.60,688.40 221.60,690.40 223.60,690.40 219.60,686.40 240.40,686.40 239.18,686.51 238.18,686.84 237.40,687.40 236.84,688.18 236.51,689.18"/>
    </edge>
    <edge id=":B4_c1" function="crossing" crossingEdges="B4C4 C4B4">
        <lane id=":B4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="238.40,673.60 238.40,686.40" outlineShape="240.40,673.60 240.40,686.40 236.40,690.40 238.40,690.40 240.40,688.40 240.40,686.40 236.40,690.40 236.40,669.60 236.51,670.82 236.84,671.82 237.40,672.60 238.18,673.16 239.18,673.49"/>
    </edge>
    <edge id=":B4_c2" function="crossing" crossingEdges="B4B3 B3B4">
        <lane id=":B4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="223.60,671.60 236.40,671.60" outlineShape="223.50,669.60 236.50,669.60 240.40,673.60 240.40,671.60 238.40,669.60 236.40,669.60 240.40,673.60 219.60,673.60 220.82,673.49 221.82,673.16 222.60,672.60 223.16,671.82 223.49,670.82"/>
    </edge>
    <edge id=":B4_c3" function="crossing" crossingEdges="B4A4 A4B4">
        <lane id=":B4_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="221.60,686.40 221.60,673.60" outlineShape="219.60,686.40 219.60,673.60 223.60,669.60 221.60,669.60 219.60,671.60 219.60,673.60 223.60,669.60 223.60,690.40 223.49,689.18 223.16,688.18 222.60,687.40 221.82,686.84 220.82,686.51"/>
    </edge>
    <edge id=":B4_w0" function="walkingarea">
        <lane id=":B4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="219.60,686.40 219.60,688.40 221.60,690.40 223.60,690.40 223.49,689.18 223.16,688.18 222.60,687.40 221.82,686.84 220.82,686.51"/>
    </edge>
    <edge id=":B4_w1" function="walkingarea">
        <lane id=":B4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="236.40,690.40 238.40,690.40 240.40,688.40 240.40,686.40 239.18,686.51 238.18,686.84 237.40,687.40 236.84,688.18 236.51,689.18"/>
    </edge>
    <edge id=":B4_w2" function="walkingarea">
        <lane id=":B4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="240.40,673.60 240.40,671.60 238.40,669.60 236.40,669.60 236.51,670.82 236.84,671.82 237.40,672.60 238.18,673.16 239.18,673.49"/>
    </edge>
    <edge id=":B4_w3" function="walkingarea">
        <lane id=":B4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="223.60,669.60 221.60,669.60 219.60,671.60 219.60,673.60 220.82,673.49 221.82,673.16 222.60,672.60 223.16,671.82 223.49,670.82"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="375.20,90.40 374.85,87.95 373.80,86.20 373.60,86.08"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="375.20,90.40 375.20,69.60"/>
        <lane id=":C0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="378.40,90.40 378.40,69.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="378.40,90.40 379.11,85.44"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="373.60,86.08 372.05,85.15 369.60,84.80"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="379.11,85.44 379.15,85.15 381.40,81.40 385.15,79.15 390.40,78.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="390.40,84.80 387.95,85.15 386.20,86.20 386.08,86.40"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="390.40,84.80 369.60,84.80"/>
        <lane id=":C0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="390.40,81.60 369.60,81.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="390.40,81.60 385.44,80.89"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="386.08,86.40 385.15,87.95 384.80,90.40"/>
    </edge>
    <edge id=":C0_19" function="internal">
        <lane id=":C0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="385.44,80.89 385.15,80.85 381.40,78.60 379.15,74.85 378.40,69.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="384.80,69.60 385.15,72.05 386.20,73.80 386.40,73.92"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="384.80,69.60 384.80,90.40"/>
        <lane id=":C0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="381.60,69.60 381.60,90.40"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="381.60,69.60 380.89,74.56"/>
    </edge>
    <edge id=":C0_20" function="internal">
        <lane id=":C0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="386.40,73.92 387.95,74.85 390.40,75.20"/>
    </edge>
    <edge id=":C0_21" function="internal">
        <lane id=":C0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="380.89,74.56 380.85,74.85 378.60,78.60 374.85,80.85 369.60,81.60"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="369.60,75.20 372.05,74.85 373.80,73.80 373.92,73.60"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="369.60,75.20 390.40,75.20"/>
        <lane id=":C0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="369.60,78.40 390.40,78.40"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="369.60,78.40 374.56,79.11"/>
    </edge>
    <edge id=":C0_22" function="internal">
        <lane id=":C0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="373.92,73.60 374.85,72.05 375.20,69.60"/>
    </edge>
    <edge id=":C0_23" function="internal">
        <lane id=":C0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="374.56,79.11 374.85,79.15 378.60,81.40 380.85,85.15 381.60,90.40"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="386.40,88.40 373.60,88.40" outlineShape="386.40,90.40 373.60,90.40 369.60,86.40 369.60,88.40 371.60,90.40 373.60,90.40 369.60,86.40 390.40,86.40 389.18,86.51 388.18,86.84 387.40,87.40 386.84,88.18 386.51,89.18"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0D0 D0C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="388.40,73.60 388.40,86.40" outlineShape="390.40,73.50 390.40,86.50 389.18,86.51 388.18,86.84 387.40,87.40 386.84,88.18 386.73,88.51 386.40,86.40 386.40,73.60 386.73,71.49 386.84,71.82 387.40,72.60 388.18,73.16 389.18,73.49"/>
    </edge>
    <edge id=":C0_c2" function="crossing" crossingEdges="C0bottom2 bottom2C0">
        <lane id=":C0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="373.60,71.60 386.40,71.60" outlineShape="373.60,69.60 386.40,69.60 390.40,73.60 390.40,71.60 388.40,69.60 386.40,69.60 390.40,73.60 369.60,73.60 370.82,73.49 371.82,73.16 372.60,72.60 373.16,71.82 373.49,70.82"/>
    </edge>
    <edge id=":C0_c3" function="crossing" crossingEdges="C0B0 B0C0">
        <lane id=":C0_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="371.60,86.40 371.60,73.60" outlineShape="369.60,86.50 369.60,73.50 370.82,73.49 371.82,73.16 372.60,72.60 373.16,71.82 373.27,71.49 373.60,73.60 373.60,86.40 373.27,88.51 373.16,88.18 372.60,87.40 371.82,86.84 370.82,86.51"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="369.60,86.40 369.60,88.40 371.60,90.40 373.60,90.40 373.49,89.18 373.16,88.18 372.60,87.40 371.82,86.84 370.82,86.51"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="386.40,90.40 388.40,90.40 390.40,88.40 390.40,86.40 389.18,86.51 388.18,86.84 387.40,87.40 386.84,88.18 386.51,89.18"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="390.40,73.60 390.40,71.60 388.40,69.60 386.40,69.60 386.51,70.82 386.84,71.82 387.40,72.60 388.18,73.16 389.18,73.49"/>
    </edge>
    <edge id=":C0_w3" function="walkingarea">
        <lane id=":C0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="373.60,69.60 371.60,69.60 369.60,71.60 369.60,73.60 370.82,73.49 371.82,73.16 372.60,72.60 373.16,71.82 373.49,70.82"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="375.20,240.40 374.85,237.95 373.80,236.20 373.60,236.08"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="375.20,240.40 375.20,219.60"/>
        <lane id=":C1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="378.40,240.40 378.40,219.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="378.40,240.40 379.11,235.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="373.60,236.08 372.05,235.15 369.60,234.80"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="379.11,235.44 379.15,235.15 381.40,231.40 385.15,229.15 390.40,228.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="390.40,234.80 387.95,235.15 386.20,236.20 386.08,236.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="390.40,234.80 369.60,234.80"/>
        <lane id=":C1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="390.40,231.60 369.60,231.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="390.40,231.60 385.44,230.89"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="386.08,236.40 385.15,237.95 384.80,240.40"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="385.44,230.89 385.15,230.85 381.40,228.60 379.15,224.85 378.40,219.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="384.80,219.60 385.15,222.05 386.20,223.80 386.40,223.92"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="384.80,219.60 384.80,240.40"/>
        <lane id=":C1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="381.60,219.60 381.60,240.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="381.60,219.60 380.89,224.56"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="386.40,223.92 387.95,224.85 390.40,225.20"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="380.89,224.56 380.85,224.85 378.60,228.60 374.85,230.85 369.60,231.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="369.60,225.20 372.05,224.85 373.80,223.80 373.92,223.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="369.60,225.20 390.40,225.20"/>
        <lane id=":C1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="369.60,228.40 390.40,228.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="369.60,228.40 374.56,229.11"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="373.92,223.60 374.85,222.05 375.20,219.60"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="374.56,229.11 374.85,229.15 378.60,231.40 380.85,235.15 381.60,240.40"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="386.40,238.40 373.60,238.40" outlineShape="386.40,240.40 373.60,240.40 369.60,236.40 369.60,238.40 371.60,240.40 373.60,240.40 369.60,236.40 390.40,236.40 389.18,236.51 388.18,236.84 387.40,237.40 386.84,238.18 386.51,239.18"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="388.40,223.60 388.40,236.40" outlineShape="390.40,223.50 390.40,236.50 386.40,240.40 388.40,240.40 390.40,238.40 390.40,236.40 386.40,240.40 386.40,219.60 386.51,220.82 386.84,221.82 387.40,222.60 388.18,223.16 389.18,223.49"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="373.60,221.60 386.40,221.60" outlineShape="373.60,219.60 386.40,219.60 390.40,223.60 390.40,221.60 388.40,219.60 386.40,219.60 390.40,223.60 369.60,223.60 370.82,223.49 371.82,223.16 372.60,222.60 373.16,221.82 373.49,220.82"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="371.60,236.40 371.60,223.60" outlineShape="369.60,236.50 369.60,223.50 373.60,219.60 371.60,219.60 369.60,221.60 369.60,223.60 373.60,219.60 373.60,240.40 373.49,239.18 373.16,238.18 372.60,237.40 371.82,236.84 370.82,236.51"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="369.60,236.40 369.60,238.40 371.60,240.40 373.60,240.40 373.49,239.18 373.16,238.18 372.60,237.40 371.82,236.84 370.82,236.51"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="386.40,240.40 388.40,240.40 390.40,238.40 390.40,236.40 389.18,236.51 388.18,236.84 387.40,237.40 386.84,238.18 386.51,239.18"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="390.40,223.60 390.40,221.60 388.40,219.60 386.40,219.60 386.51,220.82 386.84,221.82 387.40,222.60 388.18,223.16 389.18,223.49"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="373.60,219.60 371.60,219.60 369.60,221.60 369.60,223.60 370.82,223.49 371.82,223.16 372.60,222.60 373.16,221.82 373.49,220.82"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="375.20,390.40 374.85,387.95 373.80,386.20 373.60,386.08"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="375.20,390.40 375.20,369.60"/>
        <lane id=":C2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="378.40,390.40 378.40,369.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="378.40,390.40 379.11,385.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="373.60,386.08 372.05,385.15 369.60,384.80"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="379.11,385.44 379.15,385.15 381.40,381.40 385.15,379.15 390.40,378.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="390.40,384.80 387.95,385.15 386.20,386.20 386.08,386.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="390.40,384.80 369.60,384.80"/>
        <lane id=":C2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="390.40,381.60 369.60,381.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="390.40,381.60 385.44,380.89"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="386.08,386.40 385.15,387.95 384.80,390.40"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="385.44,380.89 385.15,380.85 381.40,378.60 379.15,374.85 378.40,369.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="384.80,369.60 385.15,372.05 386.20,373.80 386.40,373.92"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="384.80,369.60 384.80,390.40"/>
        <lane id=":C2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="381.60,369.60 381.60,390.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="381.60,369.60 380.89,374.56"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="386.40,373.92 387.95,374.85 390.40,375.20"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="380.89,374.56 380.85,374.85 378.60,378.60 374.85,380.85 369.60,381.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="369.60,375.20 372.05,374.85 373.80,373.80 373.92,373.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="369.60,375.20 390.40,375.20"/>
        <lane id=":C2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="369.60,378.40 390.40,378.40"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="369.60,378.40 374.56,379.11"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="373.92,373.60 374.85,372.05 375.20,369.60"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="374.56,379.11 374.85,379.15 378.60,381.40 380.85,385.15 381.60,390.40"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="386.40,388.40 373.60,388.40" outlineShape="386.40,390.40 373.60,390.40 369.60,386.40 369.60,388.40 371.60,390.40 373.60,390.40 369.60,386.40 390.40,386.40 389.18,386.51 388.18,386.84 387.40,387.40 386.84,388.18 386.51,389.18"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2D2 D2C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="388.40,373.60 388.40,386.40" outlineShape="390.40,373.60 390.40,386.40 386.40,390.40 388.40,390.40 390.40,388.40 390.40,386.40 386.40,390.40 386.40,369.60 386.51,370.82 386.84,371.82 387.40,372.60 388.18,373.16 389.18,373.49"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="373.60,371.60 386.40,371.60" outlineShape="373.60,369.60 386.40,369.60 390.40,373.60 390.40,371.60 388.40,369.60 386.40,369.60 390.40,373.60 369.60,373.60 370.82,373.49 371.82,373.16 372.60,372.60 373.16,371.82 373.49,370.82"/>
    </edge>
    <edge id=":C2_c3" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="371.60,386.40 371.60,373.60" outlineShape="369.60,386.40 369.60,373.60 373.60,369.60 371.60,369.60 369.60,371.60 369.60,373.60 373.60,369.60 373.60,390.40 373.49,389.18 373.16,388.18 372.60,387.40 371.82,386.84 370.82,386.51"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="369.60,386.40 369.60,388.40 371.60,390.40 373.60,390.40 373.49,389.18 373.16,388.18 372.60,387.40 371.82,386.84 370.82,386.51"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="386.40,390.40 388.40,390.40 390.40,388.40 390.40,386.40 389.18,386.51 388.18,386.84 387.40,387.40 386.84,388.18 386.51,389.18"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="390.40,373.60 390.40,371.60 388.40,369.60 386.40,369.60 386.51,370.82 386.84,371.82 387.40,372.60 388.18,373.16 389.18,373.49"/>
    </edge>
    <edge id=":C2_w3" function="walkingarea">
        <lane id=":C2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="373.60,369.60 371.60,369.60 369.60,371.60 369.60,373.60 370.82,373.49 371.82,373.16 372.60,372.60 373.16,371.82 373.49,370.82"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="375.20,540.40 374.85,537.95 373.80,536.20 373.60,536.08"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="375.20,540.40 375.20,519.60"/>
        <lane id=":C3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="378.40,540.40 378.40,519.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="378.40,540.40 379.11,535.44"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="373.60,536.08 372.05,535.15 369.60,534.80"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="379.11,535.44 379.15,535.15 381.40,531.40 385.15,529.15 390.40,528.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="390.40,534.80 387.95,535.15 386.20,536.20 386.08,536.40"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="390.40,534.80 369.60,534.80"/>
        <lane id=":C3_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="390.40,531.60 369.60,531.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="390.40,531.60 385.44,530.89"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="386.08,536.40 385.15,537.95 384.80,540.40"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="385.44,530.89 385.15,530.85 381.40,528.60 379.15,524.85 378.40,519.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="384.80,519.60 385.15,522.05 386.20,523.80 386.40,523.92"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="384.80,519.60 384.80,540.40"/>
        <lane id=":C3_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="381.60,519.60 381.60,540.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="381.60,519.60 380.89,524.56"/>
    </edge>
    <edge id=":C3_20" function="internal">
        <lane id=":C3_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="386.40,523.92 387.95,524.85 390.40,525.20"/>
    </edge>
    <edge id=":C3_21" function="internal">
        <lane id=":C3_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="380.89,524.56 380.85,524.85 378.60,528.60 374.85,530.85 369.60,531.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="369.60,525.20 372.05,524.85 373.80,523.80 373.92,523.60"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="369.60,525.20 390.40,525.20"/>
        <lane id=":C3_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="369.60,528.40 390.40,528.40"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="369.60,528.40 374.56,529.11"/>
    </edge>
    <edge id=":C3_22" function="internal">
        <lane id=":C3_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="373.92,523.60 374.85,522.05 375.20,519.60"/>
    </edge>
    <edge id=":C3_23" function="internal">
        <lane id=":C3_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="374.56,529.11 374.85,529.15 378.60,531.40 380.85,535.15 381.60,540.40"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3C4 C4C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="386.40,538.40 373.60,538.40" outlineShape="386.40,540.40 373.60,540.40 369.60,536.40 369.60,538.40 371.60,540.40 373.60,540.40 369.60,536.40 390.40,536.40 389.18,536.51 388.18,536.84 387.40,537.40 386.84,538.18 386.51,539.18"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3D3 D3C3">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="388.40,523.60 388.40,536.40" outlineShape="390.40,523.60 390.40,536.40 386.40,540.40 388.40,540.40 390.40,538.40 390.40,536.40 386.40,540.40 386.40,519.60 386.51,520.82 386.84,521.82 387.40,522.60 388.18,523.16 389.18,523.49"/>
    </edge>
    <edge id=":C3_c2" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="373.60,521.60 386.40,521.60" outlineShape="373.60,519.60 386.40,519.60 390.40,523.60 390.40,521.60 388.40,519.60 386.40,519.60 390.40,523.60 369.60,523.60 370.82,523.49 371.82,523.16 372.60,522.60 373.16,521.82 373.49,520.82"/>
    </edge>
    <edge id=":C3_c3" function="crossing" crossingEdges="C3B3 B3C3">
        <lane id=":C3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="371.60,536.40 371.60,523.60" outlineShape="369.60,536.40 369.60,523.60 373.60,519.60 371.60,519.60 369.60,521.60 369.60,523.60 373.60,519.60 373.60,540.40 373.49,539.18 373.16,538.18 372.60,537.40 371.82,536.84 370.82,536.51"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="369.60,536.40 369.60,538.40 371.60,540.40 373.60,540.40 373.49,539.18 373.16,538.18 372.60,537.40 371.82,536.84 370.82,536.51"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="386.40,540.40 388.40,540.40 390.40,538.40 390.40,536.40 389.18,536.51 388.18,536.84 387.40,537.40 386.84,538.18 386.51,539.18"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="390.40,523.60 390.40,521.60 388.40,519.60 386.40,519.60 386.51,520.82 386.84,521.82 387.40,522.60 388.18,523.16 389.18,523.49"/>
    </edge>
    <edge id=":C3_w3" function="walkingarea">
        <lane id=":C3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="373.60,519.60 371.60,519.60 369.60,521.60 369.60,523.60 370.82,523.49 371.82,523.16 372.60,522.60 373.16,521.82 373.49,520.82"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="375.20,690.40 374.85,687.95 373.80,686.20 373.60,686.08"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="375.20,690.40 375.20,669.60"/>
        <lane id=":C4_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="378.40,690.40 378.40,669.60"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="378.40,690.40 379.11,685.44"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="373.60,686.08 372.05,685.15 369.60,684.80"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="379.11,685.44 379.15,685.15 381.40,681.40 385.15,679.15 390.40,678.40"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="390.40,684.80 387.95,685.15 386.20,686.20 386.08,686.40"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="390.40,684.80 369.60,684.80"/>
        <lane id=":C4_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="390.40,681.60 369.60,681.60"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="390.40,681.60 385.44,680.89"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="386.08,686.40 385.15,687.95 384.80,690.40"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="385.44,680.89 385.15,680.85 381.40,678.60 379.15,674.85 378.40,669.60"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="384.80,669.60 385.15,672.05 386.20,673.80 386.40,673.92"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="384.80,669.60 384.80,690.40"/>
        <lane id=":C4_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="381.60,669.60 381.60,690.40"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="381.60,669.60 380.89,674.56"/>
    </edge>
    <edge id=":C4_20" function="internal">
        <lane id=":C4_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="386.40,673.92 387.95,674.85 390.40,675.20"/>
    </edge>
    <edge id=":C4_21" function="internal">
        <lane id=":C4_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="380.89,674.56 380.85,674.85 378.60,678.60 374.85,680.85 369.60,681.60"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="369.60,675.20 372.05,674.85 373.80,673.80 373.92,673.60"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="369.60,675.20 390.40,675.20"/>
        <lane id=":C4_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="369.60,678.40 390.40,678.40"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="369.60,678.40 374.56,679.11"/>
    </edge>
    <edge id=":C4_22" function="internal">
        <lane id=":C4_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="373.92,673.60 374.85,672.05 375.20,669.60"/>
    </edge>
    <edge id=":C4_23" function="internal">
        <lane id=":C4_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="374.56,679.11 374.85,679.15 378.60,681.40 380.85,685.15 381.60,690.40"/>
    </edge>
    <edge id=":C4_c0" function="crossing" crossingEdges="C4top2 top2C4">
        <lane id=":C4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="386.40,688.40 373.60,688.40" outlineShape="386.40,690.40 373.60,690.40 369.60,686.40 369.60,688.40 371.60,690.40 373.60,690.40 369.60,686.40 390.40,686.40 389.18,686.51 388.18,686.84 387.40,687.40 386.84,688.18 386.51,689.18"/>
    </edge>
    <edge id=":C4_c1" function="crossing" crossingEdges="C4D4 D4C4">
        <lane id=":C4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="388.40,673.60 388.40,686.40" outlineShape="390.40,673.60 390.40,686.40 386.40,690.40 388.40,690.40 390.40,688.40 390.40,686.40 386.40,690.40 386.40,669.60 386.51,670.82 386.84,671.82 387.40,672.60 388.18,673.16 389.18,673.49"/>
    </edge>
    <edge id=":C4_c2" function="crossing" crossingEdges="C4C3 C3C4">
        <lane id=":C4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="373.60,671.60 386.40,671.60" outlineShape="373.60,669.60 386.40,669.60 390.40,673.60 390.40,671.60 388.40,669.60 386.40,669.60 390.40,673.60 369.60,673.60 370.82,673.49 371.82,673.16 372.60,672.60 373.16,671.82 373.49,670.82"/>
    </edge>
    <edge id=":C4_c3" function="crossing" crossingEdges="C4B4 B4C4">
        <lane id=":C4_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="371.60,686.40 371.60,673.60" outlineShape="369.60,686.40 369.60,673.60 373.60,669.60 371.60,669.60 369.60,671.60 369.60,673.60 373.60,669.60 373.60,690.40 373.49,689.18 373.16,688.18 372.60,687.40 371.82,686.84 370.82,686.51"/>
    </edge>
    <edge id=":C4_w0" function="walkingarea">
        <lane id=":C4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="369.60,686.40 369.60,688.40 371.60,690.40 373.60,690.40 373.49,689.18 373.16,688.18 372.60,687.40 371.82,686.84 370.82,686.51"/>
    </edge>
    <edge id=":C4_w1" function="walkingarea">
        <lane id=":C4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="386.40,690.40 388.40,690.40 390.40,688.40 390.40,686.40 389.18,686.51 388.18,686.84 387.40,687.40 386.84,688.18 386.51,689.18"/>
    </edge>
    <edge id=":C4_w2" function="walkingarea">
        <lane id=":C4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="390.40,673.60 390.40,671.60 388.40,669.60 386.40,669.60 386.51,670.82 386.84,671.82 387.40,672.60 388.18,673.16 389.18,673.49"/>
    </edge>
    <edge id=":C4_w3" function="walkingarea">
        <lane id=":C4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="373.60,669.60 371.60,669.60 369.60,671.60 369.60,673.60 370.82,673.49 371.82,673.16 372.60,672.60 373.16,671.82 373.49,670.82"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="525.20,90.40 524.85,87.95 523.80,86.20 523.60,86.08"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="525.20,90.40 525.20,69.60"/>
        <lane id=":D0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="528.40,90.40 528.40,69.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="528.40,90.40 529.11,85.44"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="523.60,86.08 522.05,85.15 519.60,84.80"/>
    </edge>
    <edge id=":D0_17" function="internal">
        <lane id=":D0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="529.11,85.44 529.15,85.15 531.40,81.40 535.15,79.15 540.40,78.40"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="540.40,84.80 537.95,85.15 536.20,86.20 536.08,86.40"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="540.40,84.80 519.60,84.80"/>
        <lane id=":D0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="540.40,81.60 519.60,81.60"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="540.40,81.60 535.44,80.89"/>
    </edge>
    <edge id=":D0_18" function="internal">
        <lane id=":D0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="536.08,86.40 535.15,87.95 534.80,90.40"/>
    </edge>
    <edge id=":D0_19" function="internal">
        <lane id=":D0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="535.44,80.89 535.15,80.85 531.40,78.60 529.15,74.85 528.40,69.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="534.80,69.60 535.15,72.05 536.20,73.80 536.40,73.92"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="534.80,69.60 534.80,90.40"/>
        <lane id=":D0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="531.60,69.60 531.60,90.40"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="531.60,69.60 530.89,74.56"/>
    </edge>
    <edge id=":D0_20" function="internal">
        <lane id=":D0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="536.40,73.92 537.95,74.85 540.40,75.20"/>
    </edge>
    <edge id=":D0_21" function="internal">
        <lane id=":D0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="530.89,74.56 530.85,74.85 528.60,78.60 524.85,80.85 519.60,81.60"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="519.60,75.20 522.05,74.85 523.80,73.80 523.92,73.60"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="519.60,75.20 540.40,75.20"/>
        <lane id=":D0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="519.60,78.40 540.40,78.40"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="519.60,78.40 524.56,79.11"/>
    </edge>
    <edge id=":D0_22" function="internal">
        <lane id=":D0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="523.92,73.60 524.85,72.05 525.20,69.60"/>
    </edge>
    <edge id=":D0_23" function="internal">
        <lane id=":D0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="524.56,79.11 524.85,79.15 528.60,81.40 530.85,85.15 531.60,90.40"/>
    </edge>
    <edge id=":D0_c0" function="crossing" crossingEdges="D0D1 D1D0">
        <lane id=":D0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="536.40,88.40 523.60,88.40" outlineShape="536.40,90.40 523.60,90.40 519.60,86.40 519.60,88.40 521.60,90.40 523.60,90.40 519.60,86.40 540.40,86.40 539.18,86.51 538.18,86.84 537.40,87.40 536.84,88.18 536.51,89.18"/>
    </edge>
    <edge id=":D0_c1" function="crossing" crossingEdges="D0E0 E0D0">
        <lane id=":D0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="538.40,73.60 538.40,86.40" outlineShape="540.40,73.50 540.40,86.50 539.18,86.51 538.18,86.84 537.40,87.40 536.84,88.18 536.73,88.51 536.40,86.40 536.40,73.60 536.73,71.49 536.84,71.82 537.40,72.60 538.18,73.16 539.18,73.49"/>
    </edge>
    <edge id=":D0_c2" function="crossing" crossingEdges="D0bottom3 bottom3D0">
        <lane id=":D0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="523.60,71.60 536.40,71.60" outlineShape="523.60,69.60 536.40,69.60 540.40,73.60 540.40,71.60 538.40,69.60 536.40,69.60 540.40,73.60 519.60,73.60 520.82,73.49 521.82,73.16 522.60,72.60 523.16,71.82 523.49,70.82"/>
    </edge>
    <edge id=":D0_c3" function="crossing" crossingEdges="D0C0 C0D0">
        <lane id=":D0_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="521.60,86.40 521.60,73.60" outlineShape="519.60,86.50 519.60,73.50 520.82,73.49 521.82,73.16 522.60,72.60 523.16,71.82 523.27,71.49 523.60,73.60 523.60,86.40 523.27,88.51 523.16,88.18 522.60,87.40 521.82,86.84 520.82,86.51"/>
    </edge>
    <edge id=":D0_w0" function="walkingarea">
        <lane id=":D0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="519.60,86.40 519.60,88.40 521.60,90.40 523.60,90.40 523.49,89.18 523.16,88.18 522.60,87.40 521.82,86.84 520.82,86.51"/>
    </edge>
    <edge id=":D0_w1" function="walkingarea">
        <lane id=":D0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="536.40,90.40 538.40,90.40 540.40,88.40 540.40,86.40 539.18,86.51 538.18,86.84 537.40,87.40 536.84,88.18 536.51,89.18"/>
    </edge>
    <edge id=":D0_w2" function="walkingarea">
        <lane id=":D0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="540.40,73.60 540.40,71.60 538.40,69.60 536.40,69.60 536.51,70.82 536.84,71.82 537.40,72.60 538.18,73.16 539.18,73.49"/>
    </edge>
    <edge id=":D0_w3" function="walkingarea">
        <lane id=":D0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="523.60,69.60 521.60,69.60 519.60,71.60 519.60,73.60 520.82,73.49 521.82,73.16 522.60,72.60 523.16,71.82 523.49,70.82"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="525.20,240.40 524.85,237.95 523.80,236.20 523.60,236.08"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="525.20,240.40 525.20,219.60"/>
        <lane id=":D1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="528.40,240.40 528.40,219.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="528.40,240.40 529.11,235.44"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="523.60,236.08 522.05,235.15 519.60,234.80"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="529.11,235.44 529.15,235.15 531.40,231.40 535.15,229.15 540.40,228.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="540.40,234.80 537.95,235.15 536.20,236.20 536.08,236.40"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="540.40,234.80 519.60,234.80"/>
        <lane id=":D1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="540.40,231.60 519.60,231.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="540.40,231.60 535.44,230.89"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="536.08,236.40 535.15,237.95 534.80,240.40"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="535.44,230.89 535.15,230.85 531.40,228.60 529.15,224.85 528.40,219.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="534.80,219.60 535.15,222.05 536.20,223.80 536.40,223.92"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="534.80,219.60 534.80,240.40"/>
        <lane id=":D1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="531.60,219.60 531.60,240.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="531.60,219.60 530.89,224.56"/>
    </edge>
    <edge id=":D1_20" function="internal">
        <lane id=":D1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="536.40,223.92 537.95,224.85 540.40,225.20"/>
    </edge>
    <edge id=":D1_21" function="internal">
        <lane id=":D1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="530.89,224.56 530.85,224.85 528.60,228.60 524.85,230.85 519.60,231.60"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="519.60,225.20 522.05,224.85 523.80,223.80 523.92,223.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="519.60,225.20 540.40,225.20"/>
        <lane id=":D1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="519.60,228.40 540.40,228.40"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="519.60,228.40 524.56,229.11"/>
    </edge>
    <edge id=":D1_22" function="internal">
        <lane id=":D1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="523.92,223.60 524.85,222.05 525.20,219.60"/>
    </edge>
    <edge id=":D1_23" function="internal">
        <lane id=":D1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="524.56,229.11 524.85,229.15 528.60,231.40 530.85,235.15 531.60,240.40"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1D2 D2D1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="536.40,238.40 523.60,238.40" outlineShape="536.40,240.40 523.60,240.40 519.60,236.40 519.60,238.40 521.60,240.40 523.60,240.40 519.60,236.40 540.40,236.40 539.18,236.51 538.18,236.84 537.40,237.40 536.84,238.18 536.51,239.18"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1E1 E1D1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="538.40,223.60 538.40,236.40" outlineShape="540.40,223.50 540.40,236.50 536.40,240.40 538.40,240.40 540.40,238.40 540.40,236.40 536.40,240.40 536.40,219.60 536.51,220.82 536.84,221.82 537.40,222.60 538.18,223.16 539.18,223.49"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1D0 D0D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="523.60,221.60 536.40,221.60" outlineShape="523.60,219.60 536.40,219.60 540.40,223.60 540.40,221.60 538.40,219.60 536.40,219.60 540.40,223.60 519.60,223.60 520.82,223.49 521.82,223.16 522.60,222.60 523.16,221.82 523.49,220.82"/>
    </edge>
    <edge id=":D1_c3" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="521.60,236.40 521.60,223.60" outlineShape="519.60,236.50 519.60,223.50 523.60,219.60 521.60,219.60 519.60,221.60 519.60,223.60 523.60,219.60 523.60,240.40 523.49,239.18 523.16,238.18 522.60,237.40 521.82,236.84 520.82,236.51"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="519.60,236.40 519.60,238.40 521.60,240.40 523.60,240.40 523.49,239.18 523.16,238.18 522.60,237.40 521.82,236.84 520.82,236.51"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="536.40,240.40 538.40,240.40 540.40,238.40 540.40,236.40 539.18,236.51 538.18,236.84 537.40,237.40 536.84,238.18 536.51,239.18"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="540.40,223.60 540.40,221.60 538.40,219.60 536.40,219.60 536.51,220.82 536.84,221.82 537.40,222.60 538.18,223.16 539.18,223.49"/>
    </edge>
    <edge id=":D1_w3" function="walkingarea">
        <lane id=":D1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="523.60,219.60 521.60,219.60 519.60,221.60 519.60,223.60 520.82,223.49 521.82,223.16 522.60,222.60 523.16,221.82 523.49,220.82"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="525.20,390.40 524.85,387.95 523.80,386.20 523.60,386.08"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="525.20,390.40 525.20,369.60"/>
        <lane id=":D2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="528.40,390.40 528.40,369.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="528.40,390.40 529.11,385.44"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="523.60,386.08 522.05,385.15 519.60,384.80"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="529.11,385.44 529.15,385.15 531.40,381.40 535.15,379.15 540.40,378.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="540.40,384.80 537.95,385.15 536.20,386.20 536.08,386.40"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="540.40,384.80 519.60,384.80"/>
        <lane id=":D2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="540.40,381.60 519.60,381.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="540.40,381.60 535.44,380.89"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="536.08,386.40 535.15,387.95 534.80,390.40"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="535.44,380.89 535.15,380.85 531.40,378.60 529.15,374.85 528.40,369.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="534.80,369.60 535.15,372.05 536.20,373.80 536.40,373.92"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="534.80,369.60 534.80,390.40"/>
        <lane id=":D2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="531.60,369.60 531.60,390.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="531.60,369.60 530.89,374.56"/>
    </edge>
    <edge id=":D2_20" function="internal">
        <lane id=":D2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="536.40,373.92 537.95,374.85 540.40,375.20"/>
    </edge>
    <edge id=":D2_21" function="internal">
        <lane id=":D2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="530.89,374.56 530.85,374.85 528.60,378.60 524.85,380.85 519.60,381.60"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="519.60,375.20 522.05,374.85 523.80,373.80 523.92,373.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="519.60,375.20 540.40,375.20"/>
        <lane id=":D2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="519.60,378.40 540.40,378.40"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="519.60,378.40 524.56,379.11"/>
    </edge>
    <edge id=":D2_22" function="internal">
        <lane id=":D2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="523.92,373.60 524.85,372.05 525.20,369.60"/>
    </edge>
    <edge id=":D2_23" function="internal">
        <lane id=":D2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="524.56,379.11 524.85,379.15 528.60,381.40 530.85,385.15 531.60,390.40"/>
    </edge>
    <edge id=":D2_c0" function="crossing" crossingEdges="D2D3 D3D2">
        <lane id=":D2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="536.40,388.40 523.60,388.40" outlineShape="536.40,390.40 523.60,390.40 519.60,386.40 519.60,388.40 521.60,390.40 523.60,390.40 519.60,386.40 540.40,386.40 539.18,386.51 538.18,386.84 537.40,387.40 536.84,388.18 536.51,389.18"/>
    </edge>
    <edge id=":D2_c1" function="crossing" crossingEdges="D2E2 E2D2">
        <lane id=":D2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="538.40,373.60 538.40,386.40" outlineShape="540.40,373.60 540.40,386.40 536.40,390.40 538.40,390.40 540.40,388.40 540.40,386.40 536.40,390.40 536.40,369.60 536.51,370.82 536.84,371.82 537.40,372.60 538.18,373.16 539.18,373.49"/>
    </edge>
    <edge id=":D2_c2" function="crossing" crossingEdges="D2D1 D1D2">
        <lane id=":D2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="523.60,371.60 536.40,371.60" outlineShape="523.60,369.60 536.40,369.60 540.40,373.60 540.40,371.60 538.40,369.60 536.40,369.60 540.40,373.60 519.60,373.60 520.82,373.49 521.82,373.16 522.60,372.60 523.16,371.82 523.49,370.82"/>
    </edge>
    <edge id=":D2_c3" function="crossing" crossingEdges="D2C2 C2D2">
        <lane id=":D2_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="521.60,386.40 521.60,373.60" outlineShape="519.60,386.40 519.60,373.60 523.60,369.60 521.60,369.60 519.60,371.60 519.60,373.60 523.60,369.60 523.60,390.40 523.49,389.18 523.16,388.18 522.60,387.40 521.82,386.84 520.82,386.51"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="519.60,386.40 519.60,388.40 521.60,390.40 523.60,390.40 523.49,389.18 523.16,388.18 522.60,387.40 521.82,386.84 520.82,386.51"/>
    </edge>
    <edge id=":D2_w1" function="walkingarea">
        <lane id=":D2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="536.40,390.40 538.40,390.40 540.40,388.40 540.40,386.40 539.18,386.51 538.18,386.84 537.40,387.40 536.84,388.18 536.51,389.18"/>
    </edge>
    <edge id=":D2_w2" function="walkingarea">
        <lane id=":D2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="540.40,373.60 540.40,371.60 538.40,369.60 536.40,369.60 536.51,370.82 536.84,371.82 537.40,372.60 538.18,373.16 539.18,373.49"/>
    </edge>
    <edge id=":D2_w3" function="walkingarea">
        <lane id=":D2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="523.60,369.60 521.60,369.60 519.60,371.60 519.60,373.60 520.82,373.49 521.82,373.16 522.60,372.60 523.16,371.82 523.49,370.82"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="525.20,540.40 524.85,537.95 523.80,536.20 523.60,536.08"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="525.20,540.40 525.20,519.60"/>
        <lane id=":D3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="528.40,540.40 528.40,519.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="528.40,540.40 529.11,535.44"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="523.60,536.08 522.05,535.15 519.60,534.80"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="529.11,535.44 529.15,535.15 531.40,531.40 535.15,529.15 540.40,528.40"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="540.40,534.80 537.95,535.15 536.20,536.20 536.08,536.40"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="540.40,534.80 519.60,534.80"/>
        <lane id=":D3_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="540.40,531.60 519.60,531.60"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="540.40,531.60 535.44,530.89"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="536.08,536.40 535.15,537.95 534.80,540.40"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="535.44,530.89 535.15,530.85 531.40,528.60 529.15,524.85 528.40,519.60"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="534.80,519.60 535.15,522.05 536.20,523.80 536.40,523.92"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="534.80,519.60 534.80,540.40"/>
        <lane id=":D3_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="531.60,519.60 531.60,540.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="531.60,519.60 530.89,524.56"/>
    </edge>
    <edge id=":D3_20" function="internal">
        <lane id=":D3_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="536.40,523.92 537.95,524.85 540.40,525.20"/>
    </edge>
    <edge id=":D3_21" function="internal">
        <lane id=":D3_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="530.89,524.56 530.85,524.85 528.60,528.60 524.85,530.85 519.60,531.60"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="519.60,525.20 522.05,524.85 523.80,523.80 523.92,523.60"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="519.60,525.20 540.40,525.20"/>
        <lane id=":D3_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="519.60,528.40 540.40,528.40"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="519.60,528.40 524.56,529.11"/>
    </edge>
    <edge id=":D3_22" function="internal">
        <lane id=":D3_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="523.92,523.60 524.85,522.05 525.20,519.60"/>
    </edge>
    <edge id=":D3_23" function="internal">
        <lane id=":D3_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="524.56,529.11 524.85,529.15 528.60,531.40 530.85,535.15 531.60,540.40"/>
    </edge>
    <edge id=":D3_c0" function="crossing" crossingEdges="D3D4 D4D3">
        <lane id=":D3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="536.40,538.40 523.60,538.40" outlineShape="536.40,540.40 523.60,540.40 519.60,536.40 519.60,538.40 521.60,540.40 523.60,540.40 519.60,536.40 540.40,536.40 539.18,536.51 538.18,536.84 537.40,537.40 536.84,538.18 536.51,539.18"/>
    </edge>
    <edge id=":D3_c1" function="crossing" crossingEdges="D3E3 E3D3">
        <lane id=":D3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="538.40,523.60 538.40,536.40" outlineShape="540.40,523.60 540.40,536.40 536.40,540.40 538.40,540.40 540.40,538.40 540.40,536.40 536.40,540.40 536.40,519.60 536.51,520.82 536.84,521.82 537.40,522.60 538.18,523.16 539.18,523.49"/>
    </edge>
    <edge id=":D3_c2" function="crossing" crossingEdges="D3D2 D2D3">
        <lane id=":D3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="523.60,521.60 536.40,521.60" outlineShape="523.60,519.60 536.40,519.60 540.40,523.60 540.40,521.60 538.40,519.60 536.40,519.60 540.40,523.60 519.60,523.60 520.82,523.49 521.82,523.16 522.60,522.60 523.16,521.82 523.49,520.82"/>
    </edge>
    <edge id=":D3_c3" function="crossing" crossingEdges="D3C3 C3D3">
        <lane id=":D3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="521.60,536.40 521.60,523.60" outlineShape="519.60,536.40 519.60,523.60 523.60,519.60 521.60,519.60 519.60,521.60 519.60,523.60 523.60,519.60 523.60,540.40 523.49,539.18 523.16,538.18 522.60,537.40 521.82,536.84 520.82,536.51"/>
    </edge>
    <edge id=":D3_w0" function="walkingarea">
        <lane id=":D3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="519.60,536.40 519.60,538.40 521.60,540.40 523.60,540.40 523.49,539.18 523.16,538.18 522.60,537.40 521.82,536.84 520.82,536.51"/>
    </edge>
    <edge id=":D3_w1" function="walkingarea">
        <lane id=":D3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="536.40,540.40 538.40,540.40 540.40,538.40 540.40,536.40 539.18,536.51 538.18,536.84 537.40,537.40 536.84,538.18 536.51,539.18"/>
    </edge>
    <edge id=":D3_w2" function="walkingarea">
        <lane id=":D3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="540.40,523.60 540.40,521.60 538.40,519.60 536.40,519.60 536.51,520.82 536.84,521.82 537.40,522.60 538.18,523.16 539.18,523.49"/>
    </edge>
    <edge id=":D3_w3" function="walkingarea">
        <lane id=":D3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="523.60,519.60 521.60,519.60 519.60,521.60 519.60,523.60 520.82,523.49 521.82,523.16 522.60,522.60 523.16,521.82 523.49,520.82"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="525.20,690.40 524.85,687.95 523.80,686.20 523.60,686.08"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="525.20,690.40 525.20,669.60"/>
        <lane id=":D4_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="528.40,690.40 528.40,669.60"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="528.40,690.40 529.11,685.44"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="523.60,686.08 522.05,685.15 519.60,684.80"/>
    </edge>
    <edge id=":D4_17" function="internal">
        <lane id=":D4_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="529.11,685.44 529.15,685.15 531.40,681.40 535.15,679.15 540.40,678.40"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="540.40,684.80 537.95,685.15 536.20,686.20 536.08,686.40"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="540.40,684.80 519.60,684.80"/>
        <lane id=":D4_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="540.40,681.60 519.60,681.60"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="540.40,681.60 535.44,680.89"/>
    </edge>
    <edge id=":D4_18" function="internal">
        <lane id=":D4_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="536.08,686.40 535.15,687.95 534.80,690.40"/>
    </edge>
    <edge id=":D4_19" function="internal">
        <lane id=":D4_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="535.44,680.89 535.15,680.85 531.40,678.60 529.15,674.85 528.40,669.60"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="534.80,669.60 535.15,672.05 536.20,673.80 536.40,673.92"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="534.80,669.60 534.80,690.40"/>
        <lane id=":D4_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="531.60,669.60 531.60,690.40"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="531.60,669.60 530.89,674.56"/>
    </edge>
    <edge id=":D4_20" function="internal">
        <lane id=":D4_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="536.40,673.92 537.95,674.85 540.40,675.20"/>
    </edge>
    <edge id=":D4_21" function="internal">
        <lane id=":D4_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="530.89,674.56 530.85,674.85 528.60,678.60 524.85,680.85 519.60,681.60"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="519.60,675.20 522.05,674.85 523.80,673.80 523.92,673.60"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="519.60,675.20 540.40,675.20"/>
        <lane id=":D4_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="519.60,678.40 540.40,678.40"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="519.60,678.40 524.56,679.11"/>
    </edge>
    <edge id=":D4_22" function="internal">
        <lane id=":D4_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="523.92,673.60 524.85,672.05 525.20,669.60"/>
    </edge>
    <edge id=":D4_23" function="internal">
        <lane id=":D4_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="524.56,679.11 524.85,679.15 528.60,681.40 530.85,685.15 531.60,690.40"/>
    </edge>
    <edge id=":D4_c0" function="crossing" crossingEdges="D4top3 top3D4">
        <lane id=":D4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="536.40,688.40 523.60,688.40" outlineShape="536.40,690.40 523.60,690.40 519.60,686.40 519.60,688.40 521.60,690.40 523.60,690.40 519.60,686.40 540.40,686.40 539.18,686.51 538.18,686.84 537.40,687.40 536.84,688.18 536.51,689.18"/>
    </edge>
    <edge id=":D4_c1" function="crossing" crossingEdges="D4E4 E4D4">
        <lane id=":D4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="538.40,673.60 538.40,686.40" outlineShape="540.40,673.60 540.40,686.40 536.40,690.40 538.40,690.40 540.40,688.40 540.40,686.40 536.40,690.40 536.40,669.60 536.51,670.82 536.84,671.82 537.40,672.60 538.18,673.16 539.18,673.49"/>
    </edge>
    <edge id=":D4_c2" function="crossing" crossingEdges="D4D3 D3D4">
        <lane id=":D4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="523.60,671.60 536.40,671.60" outlineShape="523.60,669.60 536.40,669.60 540.40,673.60 540.40,671.60 538.40,669.60 536.40,669.60 540.40,673.60 519.60,673.60 520.82,673.49 521.82,673.16 522.60,672.60 523.16,671.82 523.49,670.82"/>
    </edge>
    <edge id=":D4_c3" function="crossing" crossingEdges="D4C4 C4D4">
        <lane id=":D4_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="521.60,686.40 521.60,673.60" outlineShape="519.60,686.40 519.60,673.60 523.60,669.60 521.60,669.60 519.60,671.60 519.60,673.60 523.60,669.60 523.60,690.40 523.49,689.18 523.16,688.18 522.60,687.40 521.82,686.84 520.82,686.51"/>
    </edge>
    <edge id=":D4_w0" function="walkingarea">
        <lane id=":D4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="519.60,686.40 519.60,688.40 521.60,690.40 523.60,690.40 523.49,689.18 523.16,688.18 522.60,687.40 521.82,686.84 520.82,686.51"/>
    </edge>
    <edge id=":D4_w1" function="walkingarea">
        <lane id=":D4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="536.40,690.40 538.40,690.40 540.40,688.40 540.40,686.40 539.18,686.51 538.18,686.84 537.40,687.40 536.84,688.18 536.51,689.18"/>
    </edge>
    <edge id=":D4_w2" function="walkingarea">
        <lane id=":D4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="540.40,673.60 540.40,671.60 538.40,669.60 536.40,669.60 536.51,670.82 536.84,671.82 537.40,672.60 538.18,673.16 539.18,673.49"/>
    </edge>
    <edge id=":D4_w3" function="walkingarea">
        <lane id=":D4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="523.60,669.60 521.60,669.60 519.60,671.60 519.60,673.60 520.82,673.49 521.82,673.16 522.60,672.60 523.16,671.82 523.49,670.82"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="675.20,90.40 674.85,87.95 673.80,86.20 673.60,86.08"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="675.20,90.40 675.20,69.60"/>
        <lane id=":E0_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="678.40,90.40 678.40,69.60"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="678.40,90.40 679.11,85.44"/>
    </edge>
    <edge id=":E0_16" function="internal">
        <lane id=":E0_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="673.60,86.08 672.05,85.15 669.60,84.80"/>
    </edge>
    <edge id=":E0_17" function="internal">
        <lane id=":E0_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="679.11,85.44 679.15,85.15 681.40,81.40 685.15,79.15 690.40,78.40"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="690.40,84.80 687.95,85.15 686.20,86.20 686.08,86.40"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="690.40,84.80 669.60,84.80"/>
        <lane id=":E0_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="690.40,81.60 669.60,81.60"/>
    </edge>
    <edge id=":E0_7" function="internal">
        <lane id=":E0_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="690.40,81.60 685.44,80.89"/>
    </edge>
    <edge id=":E0_18" function="internal">
        <lane id=":E0_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="686.08,86.40 685.15,87.95 684.80,90.40"/>
    </edge>
    <edge id=":E0_19" function="internal">
        <lane id=":E0_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="685.44,80.89 685.15,80.85 681.40,78.60 679.15,74.85 678.40,69.60"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="684.80,69.60 685.15,72.05 686.20,73.80 686.40,73.92"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="684.80,69.60 684.80,90.40"/>
        <lane id=":E0_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="681.60,69.60 681.60,90.40"/>
    </edge>
    <edge id=":E0_11" function="internal">
        <lane id=":E0_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="681.60,69.60 680.89,74.56"/>
    </edge>
    <edge id=":E0_20" function="internal">
        <lane id=":E0_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="686.40,73.92 687.95,74.85 690.40,75.20"/>
    </edge>
    <edge id=":E0_21" function="internal">
        <lane id=":E0_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="680.89,74.56 680.85,74.85 678.60,78.60 674.85,80.85 669.60,81.60"/>
    </edge>
    <edge id=":E0_12" function="internal">
        <lane id=":E0_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="669.60,75.20 672.05,74.85 673.80,73.80 673.92,73.60"/>
    </edge>
    <edge id=":E0_13" function="internal">
        <lane id=":E0_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="669.60,75.20 690.40,75.20"/>
        <lane id=":E0_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="669.60,78.40 690.40,78.40"/>
    </edge>
    <edge id=":E0_15" function="internal">
        <lane id=":E0_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="669.60,78.40 674.56,79.11"/>
    </edge>
    <edge id=":E0_22" function="internal">
        <lane id=":E0_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="673.92,73.60 674.85,72.05 675.20,69.60"/>
    </edge>
    <edge id=":E0_23" function="internal">
        <lane id=":E0_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="674.56,79.11 674.85,79.15 678.60,81.40 680.85,85.15 681.60,90.40"/>
    </edge>
    <edge id=":E0_c0" function="crossing" crossingEdges="E0E1 E1E0">
        <lane id=":E0_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="686.40,88.40 673.60,88.40" outlineShape="686.40,90.40 673.60,90.40 669.60,86.40 669.60,88.40 671.60,90.40 673.60,90.40 669.60,86.40 690.40,86.40 689.18,86.51 688.18,86.84 687.40,87.40 686.84,88.18 686.51,89.18"/>
    </edge>
    <edge id=":E0_c1" function="crossing" crossingEdges="E0right0 right0E0">
        <lane id=":E0_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="688.40,73.60 688.40,86.40" outlineShape="690.40,73.50 690.40,86.50 689.18,86.51 688.18,86.84 687.40,87.40 686.84,88.18 686.73,88.51 686.40,86.40 686.40,73.60 686.73,71.49 686.84,71.82 687.40,72.60 688.18,73.16 689.18,73.49"/>
    </edge>
    <edge id=":E0_c2" function="crossing" crossingEdges="E0bottom4 bottom4E0">
        <lane id=":E0_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="673.60,71.60 686.40,71.60" outlineShape="673.60,69.60 686.40,69.60 690.40,73.60 690.40,71.60 688.40,69.60 686.40,69.60 690.40,73.60 669.60,73.60 670.82,73.49 671.82,73.16 672.60,72.60 673.16,71.82 673.49,70.82"/>
    </edge>
    <edge id=":E0_c3" function="crossing" crossingEdges="E0D0 D0E0">
        <lane id=":E0_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="671.60,86.40 671.60,73.60" outlineShape="669.60,86.50 669.60,73.50 670.82,73.49 671.82,73.16 672.60,72.60 673.16,71.82 673.27,71.49 673.60,73.60 673.60,86.40 673.27,88.51 673.16,88.18 672.60,87.40 671.82,86.84 670.82,86.51"/>
    </edge>
    <edge id=":E0_w0" function="walkingarea">
        <lane id=":E0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="669.60,86.40 669.60,88.40 671.60,90.40 673.60,90.40 673.49,89.18 673.16,88.18 672.60,87.40 671.82,86.84 670.82,86.51"/>
    </edge>
    <edge id=":E0_w1" function="walkingarea">
        <lane id=":E0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="686.40,90.40 688.40,90.40 690.40,88.40 690.40,86.40 689.18,86.51 688.18,86.84 687.40,87.40 686.84,88.18 686.51,89.18"/>
    </edge>
    <edge id=":E0_w2" function="walkingarea">
        <lane id=":E0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="690.40,73.60 690.40,71.60 688.40,69.60 686.40,69.60 686.51,70.82 686.84,71.82 687.40,72.60 688.18,73.16 689.18,73.49"/>
    </edge>
    <edge id=":E0_w3" function="walkingarea">
        <lane id=":E0_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="673.60,69.60 671.60,69.60 669.60,71.60 669.60,73.60 670.82,73.49 671.82,73.16 672.60,72.60 673.16,71.82 673.49,70.82"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="675.20,240.40 674.85,237.95 673.80,236.20 673.60,236.08"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="675.20,240.40 675.20,219.60"/>
        <lane id=":E1_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="678.40,240.40 678.40,219.60"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="678.40,240.40 679.11,235.44"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="673.60,236.08 672.05,235.15 669.60,234.80"/>
    </edge>
    <edge id=":E1_17" function="internal">
        <lane id=":E1_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="679.11,235.44 679.15,235.15 681.40,231.40 685.15,229.15 690.40,228.40"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="690.40,234.80 687.95,235.15 686.20,236.20 686.08,236.40"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="690.40,234.80 669.60,234.80"/>
        <lane id=":E1_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="690.40,231.60 669.60,231.60"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="690.40,231.60 685.44,230.89"/>
    </edge>
    <edge id=":E1_18" function="internal">
        <lane id=":E1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="686.08,236.40 685.15,237.95 684.80,240.40"/>
    </edge>
    <edge id=":E1_19" function="internal">
        <lane id=":E1_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="685.44,230.89 685.15,230.85 681.40,228.60 679.15,224.85 678.40,219.60"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="684.80,219.60 685.15,222.05 686.20,223.80 686.40,223.92"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="684.80,219.60 684.80,240.40"/>
        <lane id=":E1_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="681.60,219.60 681.60,240.40"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="681.60,219.60 680.89,224.56"/>
    </edge>
    <edge id=":E1_20" function="internal">
        <lane id=":E1_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="686.40,223.92 687.95,224.85 690.40,225.20"/>
    </edge>
    <edge id=":E1_21" function="internal">
        <lane id=":E1_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="680.89,224.56 680.85,224.85 678.60,228.60 674.85,230.85 669.60,231.60"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="669.60,225.20 672.05,224.85 673.80,223.80 673.92,223.60"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="669.60,225.20 690.40,225.20"/>
        <lane id=":E1_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="669.60,228.40 690.40,228.40"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="669.60,228.40 674.56,229.11"/>
    </edge>
    <edge id=":E1_22" function="internal">
        <lane id=":E1_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="673.92,223.60 674.85,222.05 675.20,219.60"/>
    </edge>
    <edge id=":E1_23" function="internal">
        <lane id=":E1_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="674.56,229.11 674.85,229.15 678.60,231.40 680.85,235.15 681.60,240.40"/>
    </edge>
    <edge id=":E1_c0" function="crossing" crossingEdges="E1E2 E2E1">
        <lane id=":E1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="686.40,238.40 673.60,238.40" outlineShape="686.40,240.40 673.60,240.40 669.60,236.40 669.60,238.40 671.60,240.40 673.60,240.40 669.60,236.40 690.40,236.40 689.18,236.51 688.18,236.84 687.40,237.40 686.84,238.18 686.51,239.18"/>
    </edge>
    <edge id=":E1_c1" function="crossing" crossingEdges="E1right1 right1E1">
        <lane id=":E1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="688.40,223.60 688.40,236.40" outlineShape="690.40,223.50 690.40,236.50 686.40,240.40 688.40,240.40 690.40,238.40 690.40,236.40 686.40,240.40 686.40,219.60 686.51,220.82 686.84,221.82 687.40,222.60 688.18,223.16 689.18,223.49"/>
    </edge>
    <edge id=":E1_c2" function="crossing" crossingEdges="E1E0 E0E1">
        <lane id=":E1_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="673.60,221.60 686.40,221.60" outlineShape="673.60,219.60 686.40,219.60 690.40,223.60 690.40,221.60 688.40,219.60 686.40,219.60 690.40,223.60 669.60,223.60 670.82,223.49 671.82,223.16 672.60,222.60 673.16,221.82 673.49,220.82"/>
    </edge>
    <edge id=":E1_c3" function="crossing" crossingEdges="E1D1 D1E1">
        <lane id=":E1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="671.60,236.40 671.60,223.60" outlineShape="669.60,236.50 669.60,223.50 673.60,219.60 671.60,219.60 669.60,221.60 669.60,223.60 673.60,219.60 673.60,240.40 673.49,239.18 673.16,238.18 672.60,237.40 671.82,236.84 670.82,236.51"/>
    </edge>
    <edge id=":E1_w0" function="walkingarea">
        <lane id=":E1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="669.60,236.40 669.60,238.40 671.60,240.40 673.60,240.40 673.49,239.18 673.16,238.18 672.60,237.40 671.82,236.84 670.82,236.51"/>
    </edge>
    <edge id=":E1_w1" function="walkingarea">
        <lane id=":E1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="686.40,240.40 688.40,240.40 690.40,238.40 690.40,236.40 689.18,236.51 688.18,236.84 687.40,237.40 686.84,238.18 686.51,239.18"/>
    </edge>
    <edge id=":E1_w2" function="walkingarea">
        <lane id=":E1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="690.40,223.60 690.40,221.60 688.40,219.60 686.40,219.60 686.51,220.82 686.84,221.82 687.40,222.60 688.18,223.16 689.18,223.49"/>
    </edge>
    <edge id=":E1_w3" function="walkingarea">
        <lane id=":E1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="673.60,219.60 671.60,219.60 669.60,221.60 669.60,223.60 670.82,223.49 671.82,223.16 672.60,222.60 673.16,221.82 673.49,220.82"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="675.20,390.40 674.85,387.95 673.80,386.20 673.60,386.08"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="675.20,390.40 675.20,369.60"/>
        <lane id=":E2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="678.40,390.40 678.40,369.60"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="678.40,390.40 679.11,385.44"/>
    </edge>
    <edge id=":E2_16" function="internal">
        <lane id=":E2_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="673.60,386.08 672.05,385.15 669.60,384.80"/>
    </edge>
    <edge id=":E2_17" function="internal">
        <lane id=":E2_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="679.11,385.44 679.15,385.15 681.40,381.40 685.15,379.15 690.40,378.40"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="690.40,384.80 687.95,385.15 686.20,386.20 686.08,386.40"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="690.40,384.80 669.60,384.80"/>
        <lane id=":E2_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="690.40,381.60 669.60,381.60"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="690.40,381.60 685.44,380.89"/>
    </edge>
    <edge id=":E2_18" function="internal">
        <lane id=":E2_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="686.08,386.40 685.15,387.95 684.80,390.40"/>
    </edge>
    <edge id=":E2_19" function="internal">
        <lane id=":E2_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="685.44,380.89 685.15,380.85 681.40,378.60 679.15,374.85 678.40,369.60"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="684.80,369.60 685.15,372.05 686.20,373.80 686.40,373.92"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="684.80,369.60 684.80,390.40"/>
        <lane id=":E2_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="681.60,369.60 681.60,390.40"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="681.60,369.60 680.89,374.56"/>
    </edge>
    <edge id=":E2_20" function="internal">
        <lane id=":E2_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="686.40,373.92 687.95,374.85 690.40,375.20"/>
    </edge>
    <edge id=":E2_21" function="internal">
        <lane id=":E2_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="680.89,374.56 680.85,374.85 678.60,378.60 674.85,380.85 669.60,381.60"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="669.60,375.20 672.05,374.85 673.80,373.80 673.92,373.60"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="669.60,375.20 690.40,375.20"/>
        <lane id=":E2_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="669.60,378.40 690.40,378.40"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="669.60,378.40 674.56,379.11"/>
    </edge>
    <edge id=":E2_22" function="internal">
        <lane id=":E2_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="673.92,373.60 674.85,372.05 675.20,369.60"/>
    </edge>
    <edge id=":E2_23" function="internal">
        <lane id=":E2_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="674.56,379.11 674.85,379.15 678.60,381.40 680.85,385.15 681.60,390.40"/>
    </edge>
    <edge id=":E2_c0" function="crossing" crossingEdges="E2E3 E3E2">
        <lane id=":E2_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="686.40,388.40 673.60,388.40" outlineShape="686.40,390.40 673.60,390.40 669.60,386.40 669.60,388.40 671.60,390.40 673.60,390.40 669.60,386.40 690.40,386.40 689.18,386.51 688.18,386.84 687.40,387.40 686.84,388.18 686.51,389.18"/>
    </edge>
    <edge id=":E2_c1" function="crossing" crossingEdges="E2right2 right2E2">
        <lane id=":E2_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="688.40,373.60 688.40,386.40" outlineShape="690.40,373.60 690.40,386.40 686.40,390.40 688.40,390.40 690.40,388.40 690.40,386.40 686.40,390.40 686.40,369.60 686.51,370.82 686.84,371.82 687.40,372.60 688.18,373.16 689.18,373.49"/>
    </edge>
    <edge id=":E2_c2" function="crossing" crossingEdges="E2E1 E1E2">
        <lane id=":E2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="673.60,371.60 686.40,371.60" outlineShape="673.60,369.60 686.40,369.60 690.40,373.60 690.40,371.60 688.40,369.60 686.40,369.60 690.40,373.60 669.60,373.60 670.82,373.49 671.82,373.16 672.60,372.60 673.16,371.82 673.49,370.82"/>
    </edge>
    <edge id=":E2_c3" function="crossing" crossingEdges="E2D2 D2E2">
        <lane id=":E2_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="671.60,386.40 671.60,373.60" outlineShape="669.60,386.40 669.60,373.60 673.60,369.60 671.60,369.60 669.60,371.60 669.60,373.60 673.60,369.60 673.60,390.40 673.49,389.18 673.16,388.18 672.60,387.40 671.82,386.84 670.82,386.51"/>
    </edge>
    <edge id=":E2_w0" function="walkingarea">
        <lane id=":E2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="669.60,386.40 669.60,388.40 671.60,390.40 673.60,390.40 673.49,389.18 673.16,388.18 672.60,387.40 671.82,386.84 670.82,386.51"/>
    </edge>
    <edge id=":E2_w1" function="walkingarea">
        <lane id=":E2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="686.40,390.40 688.40,390.40 690.40,388.40 690.40,386.40 689.18,386.51 688.18,386.84 687.40,387.40 686.84,388.18 686.51,389.18"/>
    </edge>
    <edge id=":E2_w2" function="walkingarea">
        <lane id=":E2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="690.40,373.60 690.40,371.60 688.40,369.60 686.40,369.60 686.51,370.82 686.84,371.82 687.40,372.60 688.18,373.16 689.18,373.49"/>
    </edge>
    <edge id=":E2_w3" function="walkingarea">
        <lane id=":E2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="673.60,369.60 671.60,369.60 669.60,371.60 669.60,373.60 670.82,373.49 671.82,373.16 672.60,372.60 673.16,371.82 673.49,370.82"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="675.20,540.40 674.85,537.95 673.80,536.20 673.60,536.08"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="675.20,540.40 675.20,519.60"/>
        <lane id=":E3_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="678.40,540.40 678.40,519.60"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="678.40,540.40 679.11,535.44"/>
    </edge>
    <edge id=":E3_16" function="internal">
        <lane id=":E3_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="673.60,536.08 672.05,535.15 669.60,534.80"/>
    </edge>
    <edge id=":E3_17" function="internal">
        <lane id=":E3_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="679.11,535.44 679.15,535.15 681.40,531.40 685.15,529.15 690.40,528.40"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="690.40,534.80 687.95,535.15 686.20,536.20 686.08,536.40"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="690.40,534.80 669.60,534.80"/>
        <lane id=":E3_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="690.40,531.60 669.60,531.60"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="690.40,531.60 685.44,530.89"/>
    </edge>
    <edge id=":E3_18" function="internal">
        <lane id=":E3_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="686.08,536.40 685.15,537.95 684.80,540.40"/>
    </edge>
    <edge id=":E3_19" function="internal">
        <lane id=":E3_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="685.44,530.89 685.15,530.85 681.40,528.60 679.15,524.85 678.40,519.60"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="684.80,519.60 685.15,522.05 686.20,523.80 686.40,523.92"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="684.80,519.60 684.80,540.40"/>
        <lane id=":E3_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="681.60,519.60 681.60,540.40"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="681.60,519.60 680.89,524.56"/>
    </edge>
    <edge id=":E3_20" function="internal">
        <lane id=":E3_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="686.40,523.92 687.95,524.85 690.40,525.20"/>
    </edge>
    <edge id=":E3_21" function="internal">
        <lane id=":E3_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="680.89,524.56 680.85,524.85 678.60,528.60 674.85,530.85 669.60,531.60"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="669.60,525.20 672.05,524.85 673.80,523.80 673.92,523.60"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="669.60,525.20 690.40,525.20"/>
        <lane id=":E3_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="669.60,528.40 690.40,528.40"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="669.60,528.40 674.56,529.11"/>
    </edge>
    <edge id=":E3_22" function="internal">
        <lane id=":E3_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="673.92,523.60 674.85,522.05 675.20,519.60"/>
    </edge>
    <edge id=":E3_23" function="internal">
        <lane id=":E3_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="674.56,529.11 674.85,529.15 678.60,531.40 680.85,535.15 681.60,540.40"/>
    </edge>
    <edge id=":E3_c0" function="crossing" crossingEdges="E3E4 E4E3">
        <lane id=":E3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="686.40,538.40 673.60,538.40" outlineShape="686.40,540.40 673.60,540.40 669.60,536.40 669.60,538.40 671.60,540.40 673.60,540.40 669.60,536.40 690.40,536.40 689.18,536.51 688.18,536.84 687.40,537.40 686.84,538.18 686.51,539.18"/>
    </edge>
    <edge id=":E3_c1" function="crossing" crossingEdges="E3right3 right3E3">
        <lane id=":E3_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="688.40,523.60 688.40,536.40" outlineShape="690.40,523.60 690.40,536.40 686.40,540.40 688.40,540.40 690.40,538.40 690.40,536.40 686.40,540.40 686.40,519.60 686.51,520.82 686.84,521.82 687.40,522.60 688.18,523.16 689.18,523.49"/>
    </edge>
    <edge id=":E3_c2" function="crossing" crossingEdges="E3E2 E2E3">
        <lane id=":E3_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="673.60,521.60 686.40,521.60" outlineShape="673.60,519.60 686.40,519.60 690.40,523.60 690.40,521.60 688.40,519.60 686.40,519.60 690.40,523.60 669.60,523.60 670.82,523.49 671.82,523.16 672.60,522.60 673.16,521.82 673.49,520.82"/>
    </edge>
    <edge id=":E3_c3" function="crossing" crossingEdges="E3D3 D3E3">
        <lane id=":E3_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="671.60,536.40 671.60,523.60" outlineShape="669.60,536.40 669.60,523.60 673.60,519.60 671.60,519.60 669.60,521.60 669.60,523.60 673.60,519.60 673.60,540.40 673.49,539.18 673.16,538.18 672.60,537.40 671.82,536.84 670.82,536.51"/>
    </edge>
    <edge id=":E3_w0" function="walkingarea">
        <lane id=":E3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="669.60,536.40 669.60,538.40 671.60,540.40 673.60,540.40 673.49,539.18 673.16,538.18 672.60,537.40 671.82,536.84 670.82,536.51"/>
    </edge>
    <edge id=":E3_w1" function="walkingarea">
        <lane id=":E3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="686.40,540.40 688.40,540.40 690.40,538.40 690.40,536.40 689.18,536.51 688.18,536.84 687.40,537.40 686.84,538.18 686.51,539.18"/>
    </edge>
    <edge id=":E3_w2" function="walkingarea">
        <lane id=":E3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="690.40,523.60 690.40,521.60 688.40,519.60 686.40,519.60 686.51,520.82 686.84,521.82 687.40,522.60 688.18,523.16 689.18,523.49"/>
    </edge>
    <edge id=":E3_w3" function="walkingarea">
        <lane id=":E3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="673.60,519.60 671.60,519.60 669.60,521.60 669.60,523.60 670.82,523.49 671.82,523.16 672.60,522.60 673.16,521.82 673.49,520.82"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="675.20,690.40 674.85,687.95 673.80,686.20 673.60,686.08"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="675.20,690.40 675.20,669.60"/>
        <lane id=":E4_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="678.40,690.40 678.40,669.60"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="678.40,690.40 679.11,685.44"/>
    </edge>
    <edge id=":E4_16" function="internal">
        <lane id=":E4_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="673.60,686.08 672.05,685.15 669.60,684.80"/>
    </edge>
    <edge id=":E4_17" function="internal">
        <lane id=":E4_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="679.11,685.44 679.15,685.15 681.40,681.40 685.15,679.15 690.40,678.40"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="690.40,684.80 687.95,685.15 686.20,686.20 686.08,686.40"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="690.40,684.80 669.60,684.80"/>
        <lane id=":E4_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="690.40,681.60 669.60,681.60"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="690.40,681.60 685.44,680.89"/>
    </edge>
    <edge id=":E4_18" function="internal">
        <lane id=":E4_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="686.08,686.40 685.15,687.95 684.80,690.40"/>
    </edge>
    <edge id=":E4_19" function="internal">
        <lane id=":E4_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="685.44,680.89 685.15,680.85 681.40,678.60 679.15,674.85 678.40,669.60"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="684.80,669.60 685.15,672.05 686.20,673.80 686.40,673.92"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="684.80,669.60 684.80,690.40"/>
        <lane id=":E4_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="681.60,669.60 681.60,690.40"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="681.60,669.60 680.89,674.56"/>
    </edge>
    <edge id=":E4_20" function="internal">
        <lane id=":E4_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="686.40,673.92 687.95,674.85 690.40,675.20"/>
    </edge>
    <edge id=":E4_21" function="internal">
        <lane id=":E4_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="680.89,674.56 680.85,674.85 678.60,678.60 674.85,680.85 669.60,681.60"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="669.60,675.20 672.05,674.85 673.80,673.80 673.92,673.60"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" shape="669.60,675.20 690.40,675.20"/>
        <lane id=":E4_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" shape="669.60,678.40 690.40,678.40"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" shape="669.60,678.40 674.56,679.11"/>
    </edge>
    <edge id=":E4_22" function="internal">
        <lane id=":E4_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="673.92,673.60 674.85,672.05 675.20,669.60"/>
    </edge>
    <edge id=":E4_23" function="internal">
        <lane id=":E4_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" shape="674.56,679.11 674.85,679.15 678.60,681.40 680.85,685.15 681.60,690.40"/>
    </edge>
    <edge id=":E4_c0" function="crossing" crossingEdges="E4top4 top4E4">
        <lane id=":E4_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="686.40,688.40 673.60,688.40" outlineShape="686.40,690.40 673.60,690.40 669.60,686.40 669.60,688.40 671.60,690.40 673.60,690.40 669.60,686.40 690.40,686.40 689.18,686.51 688.18,686.84 687.40,687.40 686.84,688.18 686.51,689.18"/>
    </edge>
    <edge id=":E4_c1" function="crossing" crossingEdges="E4right4 right4E4">
        <lane id=":E4_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="688.40,673.60 688.40,686.40" outlineShape="690.40,673.60 690.40,686.40 686.40,690.40 688.40,690.40 690.40,688.40 690.40,686.40 686.40,690.40 686.40,669.60 686.51,670.82 686.84,671.82 687.40,672.60 688.18,673.16 689.18,673.49"/>
    </edge>
    <edge id=":E4_c2" function="crossing" crossingEdges="E4E3 E3E4">
        <lane id=":E4_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="673.60,671.60 686.40,671.60" outlineShape="673.60,669.60 686.40,669.60 690.40,673.60 690.40,671.60 688.40,669.60 686.40,669.60 690.40,673.60 669.60,673.60 670.82,673.49 671.82,673.16 672.60,672.60 673.16,671.82 673.49,670.82"/>
    </edge>
    <edge id=":E4_c3" function="crossing" crossingEdges="E4D4 D4E4">
        <lane id=":E4_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="671.60,686.40 671.60,673.60" outlineShape="669.60,686.40 669.60,673.60 673.60,669.60 671.60,669.60 669.60,671.60 669.60,673.60 673.60,669.60 673.60,690.40 673.49,689.18 673.16,688.18 672.60,687.40 671.82,686.84 670.82,686.51"/>
    </edge>
    <edge id=":E4_w0" function="walkingarea">
        <lane id=":E4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="669.60,686.40 669.60,688.40 671.60,690.40 673.60,690.40 673.49,689.18 673.16,688.18 672.60,687.40 671.82,686.84 670.82,686.51"/>
    </edge>
    <edge id=":E4_w1" function="walkingarea">
        <lane id=":E4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="686.40,690.40 688.40,690.40 690.40,688.40 690.40,686.40 689.18,686.51 688.18,686.84 687.40,687.40 686.84,688.18 686.51,689.18"/>
    </edge>
    <edge id=":E4_w2" function="walkingarea">
        <lane id=":E4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="690.40,673.60 690.40,671.60 688.40,669.60 686.40,669.60 686.51,670.82 686.84,671.82 687.40,672.60 688.18,673.16 689.18,673.49"/>
    </edge>
    <edge id=":E4_w3" function="walkingarea">
        <lane id=":E4_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="673.60,669.60 671.60,669.60 669.60,671.60 669.60,673.60 670.82,673.49 671.82,673.16 672.60,672.60 673.16,671.82 673.49,670.82"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="87.40,90.40 87.40,219.60"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="84.80,90.40 84.80,219.60"/>
        <lane id="A0A1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="81.60,90.40 81.60,219.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="90.40,72.60 219.60,72.60"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="90.40,75.20 219.60,75.20"/>
        <lane id="A0B0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="90.40,78.40 219.60,78.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="72.60,69.60 72.60,0.00"/>
        <lane id="A0bottom0_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="75.20,69.60 75.20,0.00"/>
        <lane id="A0bottom0_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="78.40,69.60 78.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="69.60,87.40 0.00,87.40"/>
        <lane id="A0left0_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="69.60,84.80 0.00,84.80"/>
        <lane id="A0left0_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="69.60,81.60 0.00,81.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="72.60,219.60 72.60,90.40"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="75.20,219.60 75.20,90.40"/>
        <lane id="A1A0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="78.40,219.60 78.40,90.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="87.40,240.40 87.40,369.60"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="84.80,240.40 84.80,369.60"/>
        <lane id="A1A2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="81.60,240.40 81.60,369.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="90.40,222.60 219.60,222.60"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="90.40,225.20 219.60,225.20"/>
        <lane id="A1B1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="90.40,228.40 219.60,228.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="69.60,237.40 0.00,237.40"/>
        <lane id="A1left1_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="69.60,234.80 0.00,234.80"/>
        <lane id="A1left1_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="69.60,231.60 0.00,231.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="72.60,369.60 72.60,240.40"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="75.20,369.60 75.20,240.40"/>
        <lane id="A2A1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="78.40,369.60 78.40,240.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="87.40,390.40 87.40,519.60"/>
        <lane id="A2A3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="84.80,390.40 84.80,519.60"/>
        <lane id="A2A3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="81.60,390.40 81.60,519.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="90.40,372.60 219.60,372.60"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="90.40,375.20 219.60,375.20"/>
        <lane id="A2B2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="90.40,378.40 219.60,378.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="69.60,387.40 0.00,387.40"/>
        <lane id="A2left2_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="69.60,384.80 0.00,384.80"/>
        <lane id="A2left2_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="69.60,381.60 0.00,381.60"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="72.60,519.60 72.60,390.40"/>
        <lane id="A3A2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="75.20,519.60 75.20,390.40"/>
        <lane id="A3A2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="78.40,519.60 78.40,390.40"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="87.40,540.40 87.40,669.60"/>
        <lane id="A3A4_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="84.80,540.40 84.80,669.60"/>
        <lane id="A3A4_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="81.60,540.40 81.60,669.60"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="90.40,522.60 219.60,522.60"/>
        <lane id="A3B3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="90.40,525.20 219.60,525.20"/>
        <lane id="A3B3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="90.40,528.40 219.60,528.40"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="-1">
        <lane id="A3left3_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="69.60,537.40 0.00,537.40"/>
        <lane id="A3left3_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="69.60,534.80 0.00,534.80"/>
        <lane id="A3left3_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="69.60,531.60 0.00,531.60"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="72.60,669.60 72.60,540.40"/>
        <lane id="A4A3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="75.20,669.60 75.20,540.40"/>
        <lane id="A4A3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="78.40,669.60 78.40,540.40"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="90.40,672.60 219.60,672.60"/>
        <lane id="A4B4_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="90.40,675.20 219.60,675.20"/>
        <lane id="A4B4_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="90.40,678.40 219.60,678.40"/>
    </edge>
    <edge id="A4left4" from="A4" to="left4" priority="-1">
        <lane id="A4left4_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="69.60,687.40 0.00,687.40"/>
        <lane id="A4left4_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="69.60,684.80 0.00,684.80"/>
        <lane id="A4left4_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="69.60,681.60 0.00,681.60"/>
    </edge>
    <edge id="A4top0" from="A4" to="top0" priority="-1">
        <lane id="A4top0_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="87.40,690.40 87.40,760.00"/>
        <lane id="A4top0_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="84.80,690.40 84.80,760.00"/>
        <lane id="A4top0_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="81.60,690.40 81.60,760.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="219.60,87.40 90.40,87.40"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="219.60,84.80 90.40,84.80"/>
        <lane id="B0A0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="219.60,81.60 90.40,81.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="237.40,90.40 237.40,219.60"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="234.80,90.40 234.80,219.60"/>
        <lane id="B0B1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="231.60,90.40 231.60,219.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="240.40,72.60 369.60,72.60"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="240.40,75.20 369.60,75.20"/>
        <lane id="B0C0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="240.40,78.40 369.60,78.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="222.60,69.60 222.60,0.00"/>
        <lane id="B0bottom1_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="225.20,69.60 225.20,0.00"/>
        <lane id="B0bottom1_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="228.40,69.60 228.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="219.60,237.40 90.40,237.40"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="219.60,234.80 90.40,234.80"/>
        <lane id="B1A1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="219.60,231.60 90.40,231.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="222.60,219.60 222.60,90.40"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="225.20,219.60 225.20,90.40"/>
        <lane id="B1B0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="228.40,219.60 228.40,90.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="237.40,240.40 237.40,369.60"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="234.80,240.40 234.80,369.60"/>
        <lane id="B1B2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="231.60,240.40 231.60,369.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="240.40,222.60 369.60,222.60"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="240.40,225.20 369.60,225.20"/>
        <lane id="B1C1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="240.40,228.40 369.60,228.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="219.60,387.40 90.40,387.40"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="219.60,384.80 90.40,384.80"/>
        <lane id="B2A2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="219.60,381.60 90.40,381.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="222.60,369.60 222.60,240.40"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="225.20,369.60 225.20,240.40"/>
        <lane id="B2B1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="228.40,369.60 228.40,240.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="237.40,390.40 237.40,519.60"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="234.80,390.40 234.80,519.60"/>
        <lane id="B2B3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="231.60,390.40 231.60,519.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="240.40,372.60 369.60,372.60"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="240.40,375.20 369.60,375.20"/>
        <lane id="B2C2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="240.40,378.40 369.60,378.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="219.60,537.40 90.40,537.40"/>
        <lane id="B3A3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="219.60,534.80 90.40,534.80"/>
        <lane id="B3A3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="219.60,531.60 90.40,531.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="222.60,519.60 222.60,390.40"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="225.20,519.60 225.20,390.40"/>
        <lane id="B3B2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="228.40,519.60 228.40,390.40"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="237.40,540.40 237.40,669.60"/>
        <lane id="B3B4_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="234.80,540.40 234.80,669.60"/>
        <lane id="B3B4_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="231.60,540.40 231.60,669.60"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="240.40,522.60 369.60,522.60"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="240.40,525.20 369.60,525.20"/>
        <lane id="B3C3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="240.40,528.40 369.60,528.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="219.60,687.40 90.40,687.40"/>
        <lane id="B4A4_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="219.60,684.80 90.40,684.80"/>
        <lane id="B4A4_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="219.60,681.60 90.40,681.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="222.60,669.60 222.60,540.40"/>
        <lane id="B4B3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="225.20,669.60 225.20,540.40"/>
        <lane id="B4B3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="228.40,669.60 228.40,540.40"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="240.40,672.60 369.60,672.60"/>
        <lane id="B4C4_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="240.40,675.20 369.60,675.20"/>
        <lane id="B4C4_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="240.40,678.40 369.60,678.40"/>
    </edge>
    <edge id="B4top1" from="B4" to="top1" priority="-1">
        <lane id="B4top1_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="237.40,690.40 237.40,760.00"/>
        <lane id="B4top1_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="234.80,690.40 234.80,760.00"/>
        <lane id="B4top1_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="231.60,690.40 231.60,760.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="369.60,87.40 240.40,87.40"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="369.60,84.80 240.40,84.80"/>
        <lane id="C0B0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="369.60,81.60 240.40,81.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="387.40,90.40 387.40,219.60"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="384.80,90.40 384.80,219.60"/>
        <lane id="C0C1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="381.60,90.40 381.60,219.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="390.40,72.60 519.60,72.60"/>
        <lane id="C0D0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="390.40,75.20 519.60,75.20"/>
        <lane id="C0D0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="390.40,78.40 519.60,78.40"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="372.60,69.60 372.60,0.00"/>
        <lane id="C0bottom2_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="375.20,69.60 375.20,0.00"/>
        <lane id="C0bottom2_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="378.40,69.60 378.40,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="369.60,237.40 240.40,237.40"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="369.60,234.80 240.40,234.80"/>
        <lane id="C1B1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="369.60,231.60 240.40,231.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="372.60,219.60 372.60,90.40"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="375.20,219.60 375.20,90.40"/>
        <lane id="C1C0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="378.40,219.60 378.40,90.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="387.40,240.40 387.40,369.60"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="384.80,240.40 384.80,369.60"/>
        <lane id="C1C2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="381.60,240.40 381.60,369.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="390.40,222.60 519.60,222.60"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="390.40,225.20 519.60,225.20"/>
        <lane id="C1D1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="390.40,228.40 519.60,228.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="369.60,387.40 240.40,387.40"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="369.60,384.80 240.40,384.80"/>
        <lane id="C2B2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="369.60,381.60 240.40,381.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="372.60,369.60 372.60,240.40"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="375.20,369.60 375.20,240.40"/>
        <lane id="C2C1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="378.40,369.60 378.40,240.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="387.40,390.40 387.40,519.60"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="384.80,390.40 384.80,519.60"/>
        <lane id="C2C3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="381.60,390.40 381.60,519.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="390.40,372.60 519.60,372.60"/>
        <lane id="C2D2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="390.40,375.20 519.60,375.20"/>
        <lane id="C2D2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="390.40,378.40 519.60,378.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="369.60,537.40 240.40,537.40"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="369.60,534.80 240.40,534.80"/>
        <lane id="C3B3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="369.60,531.60 240.40,531.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="372.60,519.60 372.60,390.40"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="375.20,519.60 375.20,390.40"/>
        <lane id="C3C2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="378.40,519.60 378.40,390.40"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="387.40,540.40 387.40,669.60"/>
        <lane id="C3C4_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="384.80,540.40 384.80,669.60"/>
        <lane id="C3C4_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="381.60,540.40 381.60,669.60"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="390.40,522.60 519.60,522.60"/>
        <lane id="C3D3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="390.40,525.20 519.60,525.20"/>
        <lane id="C3D3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="390.40,528.40 519.60,528.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="369.60,687.40 240.40,687.40"/>
        <lane id="C4B4_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="369.60,684.80 240.40,684.80"/>
        <lane id="C4B4_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="369.60,681.60 240.40,681.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="372.60,669.60 372.60,540.40"/>
        <lane id="C4C3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="375.20,669.60 375.20,540.40"/>
        <lane id="C4C3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="378.40,669.60 378.40,540.40"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="390.40,672.60 519.60,672.60"/>
        <lane id="C4D4_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="390.40,675.20 519.60,675.20"/>
        <lane id="C4D4_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="390.40,678.40 519.60,678.40"/>
    </edge>
    <edge id="C4top2" from="C4" to="top2" priority="-1">
        <lane id="C4top2_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="387.40,690.40 387.40,760.00"/>
        <lane id="C4top2_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="384.80,690.40 384.80,760.00"/>
        <lane id="C4top2_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="381.60,690.40 381.60,760.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="519.60,87.40 390.40,87.40"/>
        <lane id="D0C0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="519.60,84.80 390.40,84.80"/>
        <lane id="D0C0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="519.60,81.60 390.40,81.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="537.40,90.40 537.40,219.60"/>
        <lane id="D0D1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="534.80,90.40 534.80,219.60"/>
        <lane id="D0D1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="531.60,90.40 531.60,219.60"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="540.40,72.60 669.60,72.60"/>
        <lane id="D0E0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="540.40,75.20 669.60,75.20"/>
        <lane id="D0E0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="540.40,78.40 669.60,78.40"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1">
        <lane id="D0bottom3_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="522.60,69.60 522.60,0.00"/>
        <lane id="D0bottom3_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="525.20,69.60 525.20,0.00"/>
        <lane id="D0bottom3_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="528.40,69.60 528.40,0.00"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="519.60,237.40 390.40,237.40"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="519.60,234.80 390.40,234.80"/>
        <lane id="D1C1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="519.60,231.60 390.40,231.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="522.60,219.60 522.60,90.40"/>
        <lane id="D1D0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="525.20,219.60 525.20,90.40"/>
        <lane id="D1D0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="528.40,219.60 528.40,90.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="537.40,240.40 537.40,369.60"/>
        <lane id="D1D2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="534.80,240.40 534.80,369.60"/>
        <lane id="D1D2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="531.60,240.40 531.60,369.60"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="540.40,222.60 669.60,222.60"/>
        <lane id="D1E1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="540.40,225.20 669.60,225.20"/>
        <lane id="D1E1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="540.40,228.40 669.60,228.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="519.60,387.40 390.40,387.40"/>
        <lane id="D2C2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="519.60,384.80 390.40,384.80"/>
        <lane id="D2C2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="519.60,381.60 390.40,381.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="522.60,369.60 522.60,240.40"/>
        <lane id="D2D1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="525.20,369.60 525.20,240.40"/>
        <lane id="D2D1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="528.40,369.60 528.40,240.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="537.40,390.40 537.40,519.60"/>
        <lane id="D2D3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="534.80,390.40 534.80,519.60"/>
        <lane id="D2D3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="531.60,390.40 531.60,519.60"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="540.40,372.60 669.60,372.60"/>
        <lane id="D2E2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="540.40,375.20 669.60,375.20"/>
        <lane id="D2E2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="540.40,378.40 669.60,378.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="519.60,537.40 390.40,537.40"/>
        <lane id="D3C3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="519.60,534.80 390.40,534.80"/>
        <lane id="D3C3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="519.60,531.60 390.40,531.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="522.60,519.60 522.60,390.40"/>
        <lane id="D3D2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="525.20,519.60 525.20,390.40"/>
        <lane id="D3D2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="528.40,519.60 528.40,390.40"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="537.40,540.40 537.40,669.60"/>
        <lane id="D3D4_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="534.80,540.40 534.80,669.60"/>
        <lane id="D3D4_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="531.60,540.40 531.60,669.60"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="540.40,522.60 669.60,522.60"/>
        <lane id="D3E3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="540.40,525.20 669.60,525.20"/>
        <lane id="D3E3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="540.40,528.40 669.60,528.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="519.60,687.40 390.40,687.40"/>
        <lane id="D4C4_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="519.60,684.80 390.40,684.80"/>
        <lane id="D4C4_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="519.60,681.60 390.40,681.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="522.60,669.60 522.60,540.40"/>
        <lane id="D4D3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="525.20,669.60 525.20,540.40"/>
        <lane id="D4D3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="528.40,669.60 528.40,540.40"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="540.40,672.60 669.60,672.60"/>
        <lane id="D4E4_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="540.40,675.20 669.60,675.20"/>
        <lane id="D4E4_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="540.40,678.40 669.60,678.40"/>
    </edge>
    <edge id="D4top3" from="D4" to="top3" priority="-1">
        <lane id="D4top3_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="537.40,690.40 537.40,760.00"/>
        <lane id="D4top3_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="534.80,690.40 534.80,760.00"/>
        <lane id="D4top3_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="531.60,690.40 531.60,760.00"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="669.60,87.40 540.40,87.40"/>
        <lane id="E0D0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="669.60,84.80 540.40,84.80"/>
        <lane id="E0D0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="669.60,81.60 540.40,81.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="687.40,90.40 687.40,219.60"/>
        <lane id="E0E1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="684.80,90.40 684.80,219.60"/>
        <lane id="E0E1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="681.60,90.40 681.60,219.60"/>
    </edge>
    <edge id="E0bottom4" from="E0" to="bottom4" priority="-1">
        <lane id="E0bottom4_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="672.60,69.60 672.60,0.00"/>
        <lane id="E0bottom4_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="675.20,69.60 675.20,0.00"/>
        <lane id="E0bottom4_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="678.40,69.60 678.40,0.00"/>
    </edge>
    <edge id="E0right0" from="E0" to="right0" priority="-1">
        <lane id="E0right0_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="690.40,72.60 760.00,72.60"/>
        <lane id="E0right0_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="690.40,75.20 760.00,75.20"/>
        <lane id="E0right0_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="690.40,78.40 760.00,78.40"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="669.60,237.40 540.40,237.40"/>
        <lane id="E1D1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="669.60,234.80 540.40,234.80"/>
        <lane id="E1D1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="669.60,231.60 540.40,231.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="672.60,219.60 672.60,90.40"/>
        <lane id="E1E0_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="675.20,219.60 675.20,90.40"/>
        <lane id="E1E0_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="678.40,219.60 678.40,90.40"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="687.40,240.40 687.40,369.60"/>
        <lane id="E1E2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="684.80,240.40 684.80,369.60"/>
        <lane id="E1E2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="681.60,240.40 681.60,369.60"/>
    </edge>
    <edge id="E1right1" from="E1" to="right1" priority="-1">
        <lane id="E1right1_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="690.40,222.60 760.00,222.60"/>
        <lane id="E1right1_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="690.40,225.20 760.00,225.20"/>
        <lane id="E1right1_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="690.40,228.40 760.00,228.40"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="669.60,387.40 540.40,387.40"/>
        <lane id="E2D2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="669.60,384.80 540.40,384.80"/>
        <lane id="E2D2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="669.60,381.60 540.40,381.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="672.60,369.60 672.60,240.40"/>
        <lane id="E2E1_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="675.20,369.60 675.20,240.40"/>
        <lane id="E2E1_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="678.40,369.60 678.40,240.40"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="687.40,390.40 687.40,519.60"/>
        <lane id="E2E3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="684.80,390.40 684.80,519.60"/>
        <lane id="E2E3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="681.60,390.40 681.60,519.60"/>
    </edge>
    <edge id="E2right2" from="E2" to="right2" priority="-1">
        <lane id="E2right2_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="690.40,372.60 760.00,372.60"/>
        <lane id="E2right2_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="690.40,375.20 760.00,375.20"/>
        <lane id="E2right2_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="690.40,378.40 760.00,378.40"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="669.60,537.40 540.40,537.40"/>
        <lane id="E3D3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="669.60,534.80 540.40,534.80"/>
        <lane id="E3D3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="669.60,531.60 540.40,531.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="672.60,519.60 672.60,390.40"/>
        <lane id="E3E2_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="675.20,519.60 675.20,390.40"/>
        <lane id="E3E2_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="678.40,519.60 678.40,390.40"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="687.40,540.40 687.40,669.60"/>
        <lane id="E3E4_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="684.80,540.40 684.80,669.60"/>
        <lane id="E3E4_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="681.60,540.40 681.60,669.60"/>
    </edge>
    <edge id="E3right3" from="E3" to="right3" priority="-1">
        <lane id="E3right3_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="690.40,522.60 760.00,522.60"/>
        <lane id="E3right3_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="690.40,525.20 760.00,525.20"/>
        <lane id="E3right3_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="690.40,528.40 760.00,528.40"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="669.60,687.40 540.40,687.40"/>
        <lane id="E4D4_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="669.60,684.80 540.40,684.80"/>
        <lane id="E4D4_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="669.60,681.60 540.40,681.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" allow="pedestrian" speed="13.89" length="129.20" width="2.00" shape="672.60,669.60 672.60,540.40"/>
        <lane id="E4E3_1" index="1" disallow="pedestrian" speed="13.89" length="129.20" shape="675.20,669.60 675.20,540.40"/>
        <lane id="E4E3_2" index="2" disallow="pedestrian" speed="13.89" length="129.20" shape="678.40,669.60 678.40,540.40"/>
    </edge>
    <edge id="E4right4" from="E4" to="right4" priority="-1">
        <lane id="E4right4_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="690.40,672.60 760.00,672.60"/>
        <lane id="E4right4_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="690.40,675.20 760.00,675.20"/>
        <lane id="E4right4_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="690.40,678.40 760.00,678.40"/>
    </edge>
    <edge id="E4top4" from="E4" to="top4" priority="-1">
        <lane id="E4top4_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="687.40,690.40 687.40,760.00"/>
        <lane id="E4top4_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="684.80,690.40 684.80,760.00"/>
        <lane id="E4top4_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="681.60,690.40 681.60,760.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="87.40,0.00 87.40,69.60"/>
        <lane id="bottom0A0_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="84.80,0.00 84.80,69.60"/>
        <lane id="bottom0A0_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="81.60,0.00 81.60,69.60"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="237.40,0.00 237.40,69.60"/>
        <lane id="bottom1B0_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="234.80,0.00 234.80,69.60"/>
        <lane id="bottom1B0_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="231.60,0.00 231.60,69.60"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="387.40,0.00 387.40,69.60"/>
        <lane id="bottom2C0_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="384.80,0.00 384.80,69.60"/>
        <lane id="bottom2C0_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="381.60,0.00 381.60,69.60"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="D0" priority="-1">
        <lane id="bottom3D0_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="537.40,0.00 537.40,69.60"/>
        <lane id="bottom3D0_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="534.80,0.00 534.80,69.60"/>
        <lane id="bottom3D0_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="531.60,0.00 531.60,69.60"/>
    </edge>
    <edge id="bottom4E0" from="bottom4" to="E0" priority="-1">
        <lane id="bottom4E0_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="687.40,0.00 687.40,69.60"/>
        <lane id="bottom4E0_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="684.80,0.00 684.80,69.60"/>
        <lane id="bottom4E0_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="681.60,0.00 681.60,69.60"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="0.00,72.60 69.60,72.60"/>
        <lane id="left0A0_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="0.00,75.20 69.60,75.20"/>
        <lane id="left0A0_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="0.00,78.40 69.60,78.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="0.00,222.60 69.60,222.60"/>
        <lane id="left1A1_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="0.00,225.20 69.60,225.20"/>
        <lane id="left1A1_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="0.00,228.40 69.60,228.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="0.00,372.60 69.60,372.60"/>
        <lane id="left2A2_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="0.00,375.20 69.60,375.20"/>
        <lane id="left2A2_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="0.00,378.40 69.60,378.40"/>
    </edge>
    <edge id="left3A3" from="left3" to="A3" priority="-1">
        <lane id="left3A3_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="0.00,522.60 69.60,522.60"/>
        <lane id="left3A3_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="0.00,525.20 69.60,525.20"/>
        <lane id="left3A3_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="0.00,528.40 69.60,528.40"/>
    </edge>
    <edge id="left4A4" from="left4" to="A4" priority="-1">
        <lane id="left4A4_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="0.00,672.60 69.60,672.60"/>
        <lane id="left4A4_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="0.00,675.20 69.60,675.20"/>
        <lane id="left4A4_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="0.00,678.40 69.60,678.40"/>
    </edge>
    <edge id="right0E0" from="right0" to="E0" priority="-1">
        <lane id="right0E0_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="760.00,87.40 690.40,87.40"/>
        <lane id="right0E0_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="760.00,84.80 690.40,84.80"/>
        <lane id="right0E0_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="760.00,81.60 690.40,81.60"/>
    </edge>
    <edge id="right1E1" from="right1" to="E1" priority="-1">
        <lane id="right1E1_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="760.00,237.40 690.40,237.40"/>
        <lane id="right1E1_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="760.00,234.80 690.40,234.80"/>
        <lane id="right1E1_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="760.00,231.60 690.40,231.60"/>
    </edge>
    <edge id="right2E2" from="right2" to="E2" priority="-1">
        <lane id="right2E2_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="760.00,387.40 690.40,387.40"/>
        <lane id="right2E2_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="760.00,384.80 690.40,384.80"/>
        <lane id="right2E2_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="760.00,381.60 690.40,381.60"/>
    </edge>
    <edge id="right3E3" from="right3" to="E3" priority="-1">
        <lane id="right3E3_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="760.00,537.40 690.40,537.40"/>
        <lane id="right3E3_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="760.00,534.80 690.40,534.80"/>
        <lane id="right3E3_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="760.00,531.60 690.40,531.60"/>
    </edge>
    <edge id="right4E4" from="right4" to="E4" priority="-1">
        <lane id="right4E4_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="760.00,687.40 690.40,687.40"/>
        <lane id="right4E4_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="760.00,684.80 690.40,684.80"/>
        <lane id="right4E4_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="760.00,681.60 690.40,681.60"/>
    </edge>
    <edge id="top0A4" from="top0" to="A4" priority="-1">
        <lane id="top0A4_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="72.60,760.00 72.60,690.40"/>
        <lane id="top0A4_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="75.20,760.00 75.20,690.40"/>
        <lane id="top0A4_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="78.40,760.00 78.40,690.40"/>
    </edge>
    <edge id="top1B4" from="top1" to="B4" priority="-1">
        <lane id="top1B4_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="222.60,760.00 222.60,690.40"/>
        <lane id="top1B4_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="225.20,760.00 225.20,690.40"/>
        <lane id="top1B4_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="228.40,760.00 228.40,690.40"/>
    </edge>
    <edge id="top2C4" from="top2" to="C4" priority="-1">
        <lane id="top2C4_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="372.60,760.00 372.60,690.40"/>
        <lane id="top2C4_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="375.20,760.00 375.20,690.40"/>
        <lane id="top2C4_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="378.40,760.00 378.40,690.40"/>
    </edge>
    <edge id="top3D4" from="top3" to="D4" priority="-1">
        <lane id="top3D4_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="522.60,760.00 522.60,690.40"/>
        <lane id="top3D4_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="525.20,760.00 525.20,690.40"/>
        <lane id="top3D4_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="528.40,760.00 528.40,690.40"/>
    </edge>
    <edge id="top4E4" from="top4" to="E4" priority="-1">
        <lane id="top4E4_0" index="0" allow="pedestrian" speed="13.89" length="69.60" width="2.00" shape="672.60,760.00 672.60,690.40"/>
        <lane id="top4E4_1" index="1" disallow="pedestrian" speed="13.89" length="69.60" shape="675.20,760.00 675.20,690.40"/>
        <lane id="top4E4_2" index="2" disallow="pedestrian" speed="13.89" length="69.60" shape="678.40,760.00 678.40,690.40"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="A4" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="80.00" y="80.00" incLanes="A1A0_0 A1A0_1 A1A0_2 B0A0_0 B0A0_1 B0A0_2 bottom0A0_0 bottom0A0_1 bottom0A0_2 left0A0_0 left0A0_1 left0A0_2 :A0_w1_0 :A0_w2_0 :A0_w3_0 :A0_w0_0" intLanes=":A0_16_0 :A0_1_0 :A0_1_1 :A0_17_0 :A0_18_0 :A0_5_0 :A0_5_1 :A0_19_0 :A0_20_0 :A0_9_0 :A0_9_1 :A0_21_0 :A0_22_0 :A0_13_0 :A0_13_1 :A0_23_0 :A0_c0_0 :A0_c1_0 :A0_c2_0 :A0_c3_0" shape="71.60,90.40 88.40,90.40 88.62,89.29 88.90,88.90 89.29,88.62 89.79,88.46 90.40,88.40 90.40,71.60 89.29,71.38 88.90,71.10 88.62,70.71 88.46,70.21 88.40,69.60 71.60,69.60 71.38,70.71 71.10,71.10 70.71,71.38 70.21,71.54 69.60,71.60 69.60,88.40 70.71,88.62 71.10,88.90 71.38,89.29 71.54,89.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="80.00" y="230.00" incLanes="A2A1_0 A2A1_1 A2A1_2 B1A1_0 B1A1_1 B1A1_2 A0A1_0 A0A1_1 A0A1_2 left1A1_0 left1A1_1 left1A1_2 :A1_w1_0 :A1_w2_0 :A1_w3_0 :A1_w0_0" intLanes=":A1_16_0 :A1_1_0 :A1_1_1 :A1_17_0 :A1_18_0 :A1_5_0 :A1_5_1 :A1_19_0 :A1_20_0 :A1_9_0 :A1_9_1 :A1_21_0 :A1_22_0 :A1_13_0 :A1_13_1 :A1_23_0 :A1_c0_0 :A1_c1_0 :A1_c2_0 :A1_c3_0" shape="71.60,240.40 88.40,240.40 88.62,239.29 88.90,238.90 89.29,238.62 89.79,238.46 90.40,238.40 90.40,221.60 89.29,221.38 88.90,221.10 88.62,220.71 88.46,220.21 88.40,219.60 71.60,219.60 71.38,220.71 71.10,221.10 70.71,221.38 70.21,221.54 69.60,221.60 69.60,238.40 70.71,238.62 71.10,238.90 71.38,239.29 71.54,239.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="80.00" y="380.00" incLanes="A3A2_0 A3A2_1 A3A2_2 B2A2_0 B2A2_1 B2A2_2 A1A2_0 A1A2_1 A1A2_2 left2A2_0 left2A2_1 left2A2_2 :A2_w1_0 :A2_w2_0 :A2_w3_0 :A2_w0_0" intLanes=":A2_16_0 :A2_1_0 :A2_1_1 :A2_17_0 :A2_18_0 :A2_5_0 :A2_5_1 :A2_19_0 :A2_20_0 :A2_9_0 :A2_9_1 :A2_21_0 :A2_22_0 :A2_13_0 :A2_13_1 :A2_23_0 :A2_c0_0 :A2_c1_0 :A2_c2_0 :A2_c3_0" shape="71.60,390.40 88.40,390.40 88.62,389.29 88.90,388.90 89.29,388.62 89.79,388.46 90.40,388.40 90.40,371.60 89.29,371.38 88.90,371.10 88.62,370.71 88.46,370.21 88.40,369.60 71.60,369.60 71.38,370.71 71.10,371.10 70.71,371.38 70.21,371.54 69.60,371.60 69.60,388.40 70.71,388.62 71.10,388.90 71.38,389.29 71.54,389.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="A3" type="traffic_light" x="80.00" y="530.00" incLanes="A4A3_0 A4A3_1 A4A3_2 B3A3_0 B3A3_1 B3A3_2 A2A3_0 A2A3_1 A2A3_2 left3A3_0 left3A3_1 left3A3_2 :A3_w1_0 :A3_w2_0 :A3_w3_0 :A3_w0_0" intLanes=":A3_16_0 :A3_1_0 :A3_1_1 :A3_17_0 :A3_18_0 :A3_5_0 :A3_5_1 :A3_19_0 :A3_20_0 :A3_9_0 :A3_9_1 :A3_21_0 :A3_22_0 :A3_13_0 :A3_13_1 :A3_23_0 :A3_c0_0 :A3_c1_0 :A3_c2_0 :A3_c3_0" shape="71.60,540.40 88.40,540.40 88.62,539.29 88.90,538.90 89.29,538.62 89.79,538.46 90.40,538.40 90.40,521.60 89.29,521.38 88.90,521.10 88.62,520.71 88.46,520.21 88.40,519.60 71.60,519.60 71.38,520.71 71.10,521.10 70.71,521.38 70.21,521.54 69.60,521.60 69.60,538.40 70.71,538.62 71.10,538.90 71.38,539.29 71.54,539.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="A4" type="traffic_light" x="80.00" y="680.00" incLanes="top0A4_0 top0A4_1 top0A4_2 B4A4_0 B4A4_1 B4A4_2 A3A4_0 A3A4_1 A3A4_2 left4A4_0 left4A4_1 left4A4_2 :A4_w1_0 :A4_w2_0 :A4_w3_0 :A4_w0_0" intLanes=":A4_16_0 :A4_1_0 :A4_1_1 :A4_17_0 :A4_18_0 :A4_5_0 :A4_5_1 :A4_19_0 :A4_20_0 :A4_9_0 :A4_9_1 :A4_21_0 :A4_22_0 :A4_13_0 :A4_13_1 :A4_23_0 :A4_c0_0 :A4_c1_0 :A4_c2_0 :A4_c3_0" shape="71.60,690.40 88.40,690.40 88.62,689.29 88.90,688.90 89.29,688.62 89.79,688.46 90.40,688.40 90.40,671.60 89.29,671.38 88.90,671.10 88.62,670.71 88.46,670.21 88.40,669.60 71.60,669.60 71.38,670.71 71.10,671.10 70.71,671.38 70.21,671.54 69.60,671.60 69.60,688.40 70.71,688.62 71.10,688.90 71.38,689.29 71.54,689.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="230.00" y="80.00" incLanes="B1B0_0 B1B0_1 B1B0_2 C0B0_0 C0B0_1 C0B0_2 bottom1B0_0 bottom1B0_1 bottom1B0_2 A0B0_0 A0B0_1 A0B0_2 :B0_w1_0 :B0_w2_0 :B0_w3_0 :B0_w0_0" intLanes=":B0_16_0 :B0_1_0 :B0_1_1 :B0_17_0 :B0_18_0 :B0_5_0 :B0_5_1 :B0_19_0 :B0_20_0 :B0_9_0 :B0_9_1 :B0_21_0 :B0_22_0 :B0_13_0 :B0_13_1 :B0_23_0 :B0_c0_0 :B0_c1_0 :B0_c2_0 :B0_c3_0" shape="221.60,90.40 238.40,90.40 238.62,89.29 238.90,88.90 239.29,88.62 239.79,88.46 240.40,88.40 240.40,71.60 239.29,71.38 238.90,71.10 238.62,70.71 238.46,70.21 238.40,69.60 221.60,69.60 221.38,70.71 221.10,71.10 220.71,71.38 220.21,71.54 219.60,71.60 219.60,88.40 220.71,88.62 221.10,88.90 221.38,89.29 221.54,89.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="230.00" y="230.00" incLanes="B2B1_0 B2B1_1 B2B1_2 C1B1_0 C1B1_1 C1B1_2 B0B1_0 B0B1_1 B0B1_2 A1B1_0 A1B1_1 A1B1_2 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_16_0 :B1_1_0 :B1_1_1 :B1_17_0 :B1_18_0 :B1_5_0 :B1_5_1 :B1_19_0 :B1_20_0 :B1_9_0 :B1_9_1 :B1_21_0 :B1_22_0 :B1_13_0 :B1_13_1 :B1_23_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="221.60,240.40 238.40,240.40 238.62,239.29 238.90,238.90 239.29,238.62 239.79,238.46 240.40,238.40 240.40,221.60 239.29,221.38 238.90,221.10 238.62,220.71 238.46,220.21 238.40,219.60 221.60,219.60 221.38,220.71 221.10,221.10 220.71,221.38 220.21,221.54 219.60,221.60 219.60,238.40 220.71,238.62 221.10,238.90 221.38,239.29 221.54,239.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="230.00" y="380.00" incLanes="B3B2_0 B3B2_1 B3B2_2 C2B2_0 C2B2_1 C2B2_2 B1B2_0 B1B2_1 B1B2_2 A2B2_0 A2B2_1 A2B2_2 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_16_0 :B2_1_0 :B2_1_1 :B2_17_0 :B2_18_0 :B2_5_0 :B2_5_1 :B2_19_0 :B2_20_0 :B2_9_0 :B2_9_1 :B2_21_0 :B2_22_0 :B2_13_0 :B2_13_1 :B2_23_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="221.60,390.40 238.40,390.40 238.62,389.29 238.90,388.90 239.29,388.62 239.79,388.46 240.40,388.40 240.40,371.60 239.29,371.38 238.90,371.10 238.62,370.71 238.46,370.21 238.40,369.60 221.60,369.60 221.38,370.71 221.10,371.10 220.71,371.38 220.21,371.54 219.60,371.60 219.60,388.40 220.71,388.62 221.10,388.90 221.38,389.29 221.54,389.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="230.00" y="530.00" incLanes="B4B3_0 B4B3_1 B4B3_2 C3B3_0 C3B3_1 C3B3_2 B2B3_0 B2B3_1 B2B3_2 A3B3_0 A3B3_1 A3B3_2 :B3_w1_0 :B3_w2_0 :B3_w3_0 :B3_w0_0" intLanes=":B3_16_0 :B3_1_0 :B3_1_1 :B3_17_0 :B3_18_0 :B3_5_0 :B3_5_1 :B3_19_0 :B3_20_0 :B3_9_0 :B3_9_1 :B3_21_0 :B3_22_0 :B3_13_0 :B3_13_1 :B3_23_0 :B3_c0_0 :B3_c1_0 :B3_c2_0 :B3_c3_0" shape="221.60,540.40 238.40,540.40 238.62,539.29 238.90,538.90 239.29,538.62 239.79,538.46 240.40,538.40 240.40,521.60 239.29,521.38 238.90,521.10 238.62,520.71 238.46,520.21 238.40,519.60 221.60,519.60 221.38,520.71 221.10,521.10 220.71,521.38 220.21,521.54 219.60,521.60 219.60,538.40 220.71,538.62 221.10,538.90 221.38,539.29 221.54,539.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="B4" type="traffic_light" x="230.00" y="680.00" incLanes="top1B4_0 top1B4_1 top1B4_2 C4B4_0 C4B4_1 C4B4_2 B3B4_0 B3B4_1 B3B4_2 A4B4_0 A4B4_1 A4B4_2 :B4_w1_0 :B4_w2_0 :B4_w3_0 :B4_w0_0" intLanes=":B4_16_0 :B4_1_0 :B4_1_1 :B4_17_0 :B4_18_0 :B4_5_0 :B4_5_1 :B4_19_0 :B4_20_0 :B4_9_0 :B4_9_1 :B4_21_0 :B4_22_0 :B4_13_0 :B4_13_1 :B4_23_0 :B4_c0_0 :B4_c1_0 :B4_c2_0 :B4_c3_0" shape="221.60,690.40 238.40,690.40 238.62,689.29 238.90,688.90 239.29,688.62 239.79,688.46 240.40,688.40 240.40,671.60 239.29,671.38 238.90,671.10 238.62,670.71 238.46,670.21 238.40,669.60 221.60,669.60 221.38,670.71 221.10,671.10 220.71,671.38 220.21,671.54 219.60,671.60 219.60,688.40 220.71,688.62 221.10,688.90 221.38,689.29 221.54,689.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="380.00" y="80.00" incLanes="C1C0_0 C1C0_1 C1C0_2 D0C0_0 D0C0_1 D0C0_2 bottom2C0_0 bottom2C0_1 bottom2C0_2 B0C0_0 B0C0_1 B0C0_2 :C0_w1_0 :C0_w2_0 :C0_w3_0 :C0_w0_0" intLanes=":C0_16_0 :C0_1_0 :C0_1_1 :C0_17_0 :C0_18_0 :C0_5_0 :C0_5_1 :C0_19_0 :C0_20_0 :C0_9_0 :C0_9_1 :C0_21_0 :C0_22_0 :C0_13_0 :C0_13_1 :C0_23_0 :C0_c0_0 :C0_c1_0 :C0_c2_0 :C0_c3_0" shape="371.60,90.40 388.40,90.40 388.62,89.29 388.90,88.90 389.29,88.62 389.79,88.46 390.40,88.40 390.40,71.60 389.29,71.38 388.90,71.10 388.62,70.71 388.46,70.21 388.40,69.60 371.60,69.60 371.38,70.71 371.10,71.10 370.71,71.38 370.21,71.54 369.60,71.60 369.60,88.40 370.71,88.62 371.10,88.90 371.38,89.29 371.54,89.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="380.00" y="230.00" incLanes="C2C1_0 C2C1_1 C2C1_2 D1C1_0 D1C1_1 D1C1_2 C0C1_0 C0C1_1 C0C1_2 B1C1_0 B1C1_1 B1C1_2 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_16_0 :C1_1_0 :C1_1_1 :C1_17_0 :C1_18_0 :C1_5_0 :C1_5_1 :C1_19_0 :C1_20_0 :C1_9_0 :C1_9_1 :C1_21_0 :C1_22_0 :C1_13_0 :C1_13_1 :C1_23_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="371.60,240.40 388.40,240.40 388.62,239.29 388.90,238.90 389.29,238.62 389.79,238.46 390.40,238.40 390.40,221.60 389.29,221.38 388.90,221.10 388.62,220.71 388.46,220.21 388.40,219.60 371.60,219.60 371.38,220.71 371.10,221.10 370.71,221.38 370.21,221.54 369.60,221.60 369.60,238.40 370.71,238.62 371.10,238.90 371.38,239.29 371.54,239.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="380.00" y="380.00" incLanes="C3C2_0 C3C2_1 C3C2_2 D2C2_0 D2C2_1 D2C2_2 C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2 :C2_w1_0 :C2_w2_0 :C2_w3_0 :C2_w0_0" intLanes=":C2_16_0 :C2_1_0 :C2_1_1 :C2_17_0 :C2_18_0 :C2_5_0 :C2_5_1 :C2_19_0 :C2_20_0 :C2_9_0 :C2_9_1 :C2_21_0 :C2_22_0 :C2_13_0 :C2_13_1 :C2_23_0 :C2_c0_0 :C2_c1_0 :C2_c2_0 :C2_c3_0" shape="371.60,390.40 388.40,390.40 388.62,389.29 388.90,388.90 389.29,388.62 389.79,388.46 390.40,388.40 390.40,371.60 389.29,371.38 388.90,371.10 388.62,370.71 388.46,370.21 388.40,369.60 371.60,369.60 371.38,370.71 371.10,371.10 370.71,371.38 370.21,371.54 369.60,371.60 369.60,388.40 370.71,388.62 371.10,388.90 371.38,389.29 371.54,389.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="380.00" y="530.00" incLanes="C4C3_0 C4C3_1 C4C3_2 D3C3_0 D3C3_1 D3C3_2 C2C3_0 C2C3_1 C2C3_2 B3C3_0 B3C3_1 B3C3_2 :C3_w1_0 :C3_w2_0 :C3_w3_0 :C3_w0_0" intLanes=":C3_16_0 :C3_1_0 :C3_1_1 :C3_17_0 :C3_18_0 :C3_5_0 :C3_5_1 :C3_19_0 :C3_20_0 :C3_9_0 :C3_9_1 :C3_21_0 :C3_22_0 :C3_13_0 :C3_13_1 :C3_23_0 :C3_c0_0 :C3_c1_0 :C3_c2_0 :C3_c3_0" shape="371.60,540.40 388.40,540.40 388.62,539.29 388.90,538.90 389.29,538.62 389.79,538.46 390.40,538.40 390.40,521.60 389.29,521.38 388.90,521.10 388.62,520.71 388.46,520.21 388.40,519.60 371.60,519.60 371.38,520.71 371.10,521.10 370.71,521.38 370.21,521.54 369.60,521.60 369.60,538.40 370.71,538.62 371.10,538.90 371.38,539.29 371.54,539.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="C4" type="traffic_light" x="380.00" y="680.00" incLanes="top2C4_0 top2C4_1 top2C4_2 D4C4_0 D4C4_1 D4C4_2 C3C4_0 C3C4_1 C3C4_2 B4C4_0 B4C4_1 B4C4_2 :C4_w1_0 :C4_w2_0 :C4_w3_0 :C4_w0_0" intLanes=":C4_16_0 :C4_1_0 :C4_1_1 :C4_17_0 :C4_18_0 :C4_5_0 :C4_5_1 :C4_19_0 :C4_20_0 :C4_9_0 :C4_9_1 :C4_21_0 :C4_22_0 :C4_13_0 :C4_13_1 :C4_23_0 :C4_c0_0 :C4_c1_0 :C4_c2_0 :C4_c3_0" shape="371.60,690.40 388.40,690.40 388.62,689.29 388.90,688.90 389.29,688.62 389.79,688.46 390.40,688.40 390.40,671.60 389.29,671.38 388.90,671.10 388.62,670.71 388.46,670.21 388.40,669.60 371.60,669.60 371.38,670.71 371.10,671.10 370.71,671.38 370.21,671.54 369.60,671.60 369.60,688.40 370.71,688.62 371.10,688.90 371.38,689.29 371.54,689.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="530.00" y="80.00" incLanes="D1D0_0 D1D0_1 D1D0_2 E0D0_0 E0D0_1 E0D0_2 bottom3D0_0 bottom3D0_1 bottom3D0_2 C0D0_0 C0D0_1 C0D0_2 :D0_w1_0 :D0_w2_0 :D0_w3_0 :D0_w0_0" intLanes=":D0_16_0 :D0_1_0 :D0_1_1 :D0_17_0 :D0_18_0 :D0_5_0 :D0_5_1 :D0_19_0 :D0_20_0 :D0_9_0 :D0_9_1 :D0_21_0 :D0_22_0 :D0_13_0 :D0_13_1 :D0_23_0 :D0_c0_0 :D0_c1_0 :D0_c2_0 :D0_c3_0" shape="521.60,90.40 538.40,90.40 538.62,89.29 538.90,88.90 539.29,88.62 539.79,88.46 540.40,88.40 540.40,71.60 539.29,71.38 538.90,71.10 538.62,70.71 538.46,70.21 538.40,69.60 521.60,69.60 521.38,70.71 521.10,71.10 520.71,71.38 520.21,71.54 519.60,71.60 519.60,88.40 520.71,88.62 521.10,88.90 521.38,89.29 521.54,89.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="530.00" y="230.00" incLanes="D2D1_0 D2D1_1 D2D1_2 E1D1_0 E1D1_1 E1D1_2 D0D1_0 D0D1_1 D0D1_2 C1D1_0 C1D1_1 C1D1_2 :D1_w1_0 :D1_w2_0 :D1_w3_0 :D1_w0_0" intLanes=":D1_16_0 :D1_1_0 :D1_1_1 :D1_17_0 :D1_18_0 :D1_5_0 :D1_5_1 :D1_19_0 :D1_20_0 :D1_9_0 :D1_9_1 :D1_21_0 :D1_22_0 :D1_13_0 :D1_13_1 :D1_23_0 :D1_c0_0 :D1_c1_0 :D1_c2_0 :D1_c3_0" shape="521.60,240.40 538.40,240.40 538.62,239.29 538.90,238.90 539.29,238.62 539.79,238.46 540.40,238.40 540.40,221.60 539.29,221.38 538.90,221.10 538.62,220.71 538.46,220.21 538.40,219.60 521.60,219.60 521.38,220.71 521.10,221.10 520.71,221.38 520.21,221.54 519.60,221.60 519.60,238.40 520.71,238.62 521.10,238.90 521.38,239.29 521.54,239.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D2" type="traffic_light" x="530.00" y="380.00" incLanes="D3D2_0 D3D2_1 D3D2_2 E2D2_0 E2D2_1 E2D2_2 D1D2_0 D1D2_1 D1D2_2 C2D2_0 C2D2_1 C2D2_2 :D2_w1_0 :D2_w2_0 :D2_w3_0 :D2_w0_0" intLanes=":D2_16_0 :D2_1_0 :D2_1_1 :D2_17_0 :D2_18_0 :D2_5_0 :D2_5_1 :D2_19_0 :D2_20_0 :D2_9_0 :D2_9_1 :D2_21_0 :D2_22_0 :D2_13_0 :D2_13_1 :D2_23_0 :D2_c0_0 :D2_c1_0 :D2_c2_0 :D2_c3_0" shape="521.60,390.40 538.40,390.40 538.62,389.29 538.90,388.90 539.29,388.62 539.79,388.46 540.40,388.40 540.40,371.60 539.29,371.38 538.90,371.10 538.62,370.71 538.46,370.21 538.40,369.60 521.60,369.60 521.38,370.71 521.10,371.10 520.71,371.38 520.21,371.54 519.60,371.60 519.60,388.40 520.71,388.62 521.10,388.90 521.38,389.29 521.54,389.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D3" type="traffic_light" x="530.00" y="530.00" incLanes="D4D3_0 D4D3_1 D4D3_2 E3D3_0 E3D3_1 E3D3_2 D2D3_0 D2D3_1 D2D3_2 C3D3_0 C3D3_1 C3D3_2 :D3_w1_0 :D3_w2_0 :D3_w3_0 :D3_w0_0" intLanes=":D3_16_0 :D3_1_0 :D3_1_1 :D3_17_0 :D3_18_0 :D3_5_0 :D3_5_1 :D3_19_0 :D3_20_0 :D3_9_0 :D3_9_1 :D3_21_0 :D3_22_0 :D3_13_0 :D3_13_1 :D3_23_0 :D3_c0_0 :D3_c1_0 :D3_c2_0 :D3_c3_0" shape="521.60,540.40 538.40,540.40 538.62,539.29 538.90,538.90 539.29,538.62 539.79,538.46 540.40,538.40 540.40,521.60 539.29,521.38 538.90,521.10 538.62,520.71 538.46,520.21 538.40,519.60 521.60,519.60 521.38,520.71 521.10,521.10 520.71,521.38 520.21,521.54 519.60,521.60 519.60,538.40 520.71,538.62 521.10,538.90 521.38,539.29 521.54,539.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="D4" type="traffic_light" x="530.00" y="680.00" incLanes="top3D4_0 top3D4_1 top3D4_2 E4D4_0 E4D4_1 E4D4_2 D3D4_0 D3D4_1 D3D4_2 C4D4_0 C4D4_1 C4D4_2 :D4_w1_0 :D4_w2_0 :D4_w3_0 :D4_w0_0" intLanes=":D4_16_0 :D4_1_0 :D4_1_1 :D4_17_0 :D4_18_0 :D4_5_0 :D4_5_1 :D4_19_0 :D4_20_0 :D4_9_0 :D4_9_1 :D4_21_0 :D4_22_0 :D4_13_0 :D4_13_1 :D4_23_0 :D4_c0_0 :D4_c1_0 :D4_c2_0 :D4_c3_0" shape="521.60,690.40 538.40,690.40 538.62,689.29 538.90,688.90 539.29,688.62 539.79,688.46 540.40,688.40 540.40,671.60 539.29,671.38 538.90,671.10 538.62,670.71 538.46,670.21 538.40,669.60 521.60,669.60 521.38,670.71 521.10,671.10 520.71,671.38 520.21,671.54 519.60,671.60 519.60,688.40 520.71,688.62 521.10,688.90 521.38,689.29 521.54,689.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="E0" type="traffic_light" x="680.00" y="80.00" incLanes="E1E0_0 E1E0_1 E1E0_2 right0E0_0 right0E0_1 right0E0_2 bottom4E0_0 bottom4E0_1 bottom4E0_2 D0E0_0 D0E0_1 D0E0_2 :E0_w1_0 :E0_w2_0 :E0_w3_0 :E0_w0_0" intLanes=":E0_16_0 :E0_1_0 :E0_1_1 :E0_17_0 :E0_18_0 :E0_5_0 :E0_5_1 :E0_19_0 :E0_20_0 :E0_9_0 :E0_9_1 :E0_21_0 :E0_22_0 :E0_13_0 :E0_13_1 :E0_23_0 :E0_c0_0 :E0_c1_0 :E0_c2_0 :E0_c3_0" shape="671.60,90.40 688.40,90.40 688.62,89.29 688.90,88.90 689.29,88.62 689.79,88.46 690.40,88.40 690.40,71.60 689.29,71.38 688.90,71.10 688.62,70.71 688.46,70.21 688.40,69.60 671.60,69.60 671.38,70.71 671.10,71.10 670.71,71.38 670.21,71.54 669.60,71.60 669.60,88.40 670.71,88.62 671.10,88.90 671.38,89.29 671.54,89.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="E1" type="traffic_light" x="680.00" y="230.00" incLanes="E2E1_0 E2E1_1 E2E1_2 right1E1_0 right1E1_1 right1E1_2 E0E1_0 E0E1_1 E0E1_2 D1E1_0 D1E1_1 D1E1_2 :E1_w1_0 :E1_w2_0 :E1_w3_0 :E1_w0_0" intLanes=":E1_16_0 :E1_1_0 :E1_1_1 :E1_17_0 :E1_18_0 :E1_5_0 :E1_5_1 :E1_19_0 :E1_20_0 :E1_9_0 :E1_9_1 :E1_21_0 :E1_22_0 :E1_13_0 :E1_13_1 :E1_23_0 :E1_c0_0 :E1_c1_0 :E1_c2_0 :E1_c3_0" shape="671.60,240.40 688.40,240.40 688.62,239.29 688.90,238.90 689.29,238.62 689.79,238.46 690.40,238.40 690.40,221.60 689.29,221.38 688.90,221.10 688.62,220.71 688.46,220.21 688.40,219.60 671.60,219.60 671.38,220.71 671.10,221.10 670.71,221.38 670.21,221.54 669.60,221.60 669.60,238.40 670.71,238.62 671.10,238.90 671.38,239.29 671.54,239.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="E2" type="traffic_light" x="680.00" y="380.00" incLanes="E3E2_0 E3E2_1 E3E2_2 right2E2_0 right2E2_1 right2E2_2 E1E2_0 E1E2_1 E1E2_2 D2E2_0 D2E2_1 D2E2_2 :E2_w1_0 :E2_w2_0 :E2_w3_0 :E2_w0_0" intLanes=":E2_16_0 :E2_1_0 :E2_1_1 :E2_17_0 :E2_18_0 :E2_5_0 :E2_5_1 :E2_19_0 :E2_20_0 :E2_9_0 :E2_9_1 :E2_21_0 :E2_22_0 :E2_13_0 :E2_13_1 :E2_23_0 :E2_c0_0 :E2_c1_0 :E2_c2_0 :E2_c3_0" shape="671.60,390.40 688.40,390.40 688.62,389.29 688.90,388.90 689.29,388.62 689.79,388.46 690.40,388.40 690.40,371.60 689.29,371.38 688.90,371.10 688.62,370.71 688.46,370.21 688.40,369.60 671.60,369.60 671.38,370.71 671.10,371.10 670.71,371.38 670.21,371.54 669.60,371.60 669.60,388.40 670.71,388.62 671.10,388.90 671.38,389.29 671.54,389.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="E3" type="traffic_light" x="680.00" y="530.00" incLanes="E4E3_0 E4E3_1 E4E3_2 right3E3_0 right3E3_1 right3E3_2 E2E3_0 E2E3_1 E2E3_2 D3E3_0 D3E3_1 D3E3_2 :E3_w1_0 :E3_w2_0 :E3_w3_0 :E3_w0_0" intLanes=":E3_16_0 :E3_1_0 :E3_1_1 :E3_17_0 :E3_18_0 :E3_5_0 :E3_5_1 :E3_19_0 :E3_20_0 :E3_9_0 :E3_9_1 :E3_21_0 :E3_22_0 :E3_13_0 :E3_13_1 :E3_23_0 :E3_c0_0 :E3_c1_0 :E3_c2_0 :E3_c3_0" shape="671.60,540.40 688.40,540.40 688.62,539.29 688.90,538.90 689.29,538.62 689.79,538.46 690.40,538.40 690.40,521.60 689.29,521.38 688.90,521.10 688.62,520.71 688.46,520.21 688.40,519.60 671.60,519.60 671.38,520.71 671.10,521.10 670.71,521.38 670.21,521.54 669.60,521.60 669.60,538.40 670.71,538.62 671.10,538.90 671.38,539.29 671.54,539.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="E4" type="traffic_light" x="680.00" y="680.00" incLanes="top4E4_0 top4E4_1 top4E4_2 right4E4_0 right4E4_1 right4E4_2 E3E4_0 E3E4_1 E3E4_2 D4E4_0 D4E4_1 D4E4_2 :E4_w1_0 :E4_w2_0 :E4_w3_0 :E4_w0_0" intLanes=":E4_16_0 :E4_1_0 :E4_1_1 :E4_17_0 :E4_18_0 :E4_5_0 :E4_5_1 :E4_19_0 :E4_20_0 :E4_9_0 :E4_9_1 :E4_21_0 :E4_22_0 :E4_13_0 :E4_13_1 :E4_23_0 :E4_c0_0 :E4_c1_0 :E4_c2_0 :E4_c3_0" shape="671.60,690.40 688.40,690.40 688.62,689.29 688.90,688.90 689.29,688.62 689.79,688.46 690.40,688.40 690.40,671.60 689.29,671.38 688.90,671.10 688.62,670.71 688.46,670.21 688.40,669.60 671.60,669.60 671.38,670.71 671.10,671.10 670.71,671.38 670.21,671.54 669.60,671.60 669.60,688.40 670.71,688.62 671.10,688.90 671.38,689.29 671.54,689.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="80.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1 A0bottom0_2" intLanes="" shape="80.00,0.00 71.60,0.00 80.00,0.00" fringe="outer"/>
    <junction id="bottom1" type="dead_end" x="230.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1 B0bottom1_2" intLanes="" shape="230.00,0.00 221.60,0.00 230.00,0.00" fringe="outer"/>
    <junction id="bottom2" type="dead_end" x="380.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1 C0bottom2_2" intLanes="" shape="380.00,0.00 371.60,0.00 380.00,0.00" fringe="outer"/>
    <junction id="bottom3" type="dead_end" x="530.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1 D0bottom3_2" intLanes="" shape="530.00,0.00 521.60,0.00 530.00,0.00" fringe="outer"/>
    <junction id="bottom4" type="dead_end" x="680.00" y="0.00" incLanes="E0bottom4_0 E0bottom4_1 E0bottom4_2" intLanes="" shape="680.00,0.00 671.60,0.00 680.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="80.00" incLanes="A0left0_0 A0left0_1 A0left0_2" intLanes="" shape="0.00,80.00 0.00,88.40 0.00,80.00" fringe="outer"/>
    <junction id="left1" type="dead_end" x="0.00" y="230.00" incLanes="A1left1_0 A1left1_1 A1left1_2" intLanes="" shape="0.00,230.00 0.00,238.40 0.00,230.00" fringe="outer"/>
    <junction id="left2" type="dead_end" x="0.00" y="380.00" incLanes="A2left2_0 A2left2_1 A2left2_2" intLanes="" shape="0.00,380.00 0.00,388.40 0.00,380.00" fringe="outer"/>
    <junction id="left3" type="dead_end" x="0.00" y="530.00" incLanes="A3left3_0 A3left3_1 A3left3_2" intLanes="" shape="0.00,530.00 0.00,538.40 0.00,530.00" fringe="outer"/>
    <junction id="left4" type="dead_end" x="0.00" y="680.00" incLanes="A4left4_0 A4left4_1 A4left4_2" intLanes="" shape="0.00,680.00 0.00,688.40 0.00,680.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="760.00" y="80.00" incLanes="E0right0_0 E0right0_1 E0right0_2" intLanes="" shape="760.00,80.00 760.00,71.60 760.00,80.00" fringe="outer"/>
    <junction id="right1" type="dead_end" x="760.00" y="230.00" incLanes="E1right1_0 E1right1_1 E1right1_2" intLanes="" shape="760.00,230.00 760.00,221.60 760.00,230.00" fringe="outer"/>
    <junction id="right2" type="dead_end" x="760.00" y="380.00" incLanes="E2right2_0 E2right2_1 E2right2_2" intLanes="" shape="760.00,380.00 760.00,371.60 760.00,380.00" fringe="outer"/>
    <junction id="right3" type="dead_end" x="760.00" y="530.00" incLanes="E3right3_0 E3right3_1 E3right3_2" intLanes="" shape="760.00,530.00 760.00,521.60 760.00,530.00" fringe="outer"/>
    <junction id="right4" type="dead_end" x="760.00" y="680.00" incLanes="E4right4_0 E4right4_1 E4right4_2" intLanes="" shape="760.00,680.00 760.00,671.60 760.00,680.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="80.00" y="760.00" incLanes="A4top0_0 A4top0_1 A4top0_2" intLanes="" shape="80.00,760.00 88.40,760.00 80.00,760.00" fringe="outer"/>
    <junction id="top1" type="dead_end" x="230.00" y="760.00" incLanes="B4top1_0 B4top1_1 B4top1_2" intLanes="" shape="230.00,760.00 238.40,760.00 230.00,760.00" fringe="outer"/>
    <junction id="top2" type="dead_end" x="380.00" y="760.00" incLanes="C4top2_0 C4top2_1 C4top2_2" intLanes="" shape="380.00,760.00 388.40,760.00 380.00,760.00" fringe="outer"/>
    <junction id="top3" type="dead_end" x="530.00" y="760.00" incLanes="D4top3_0 D4top3_1 D4top3_2" intLanes="" shape="530.00,760.00 538.40,760.00 530.00,760.00" fringe="outer"/>
    <junction id="top4" type="dead_end" x="680.00" y="760.00" incLanes="E4top4_0 E4top4_1 E4top4_2" intLanes="" shape="680.00,760.00 688.40,760.00 680.00,760.00" fringe="outer"/>

    <junction id=":A0_16_0" type="internal" x="73.60" y="86.08" incLanes=":A0_0_0" intLanes=":A0_5_0 :A0_5_1 :A0_11_0 :A0_c0_0 :A0_c3_0"/>
    <junction id=":A0_17_0" type="internal" x="79.11" y="85.44" incLanes=":A0_3_0 bottom0A0_1 bottom0A0_2" intLanes=":A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_13_0 :A0_13_1 :A0_15_0 :A0_c0_0 :A0_c1_0"/>
    <junction id=":A0_18_0" type="internal" x="86.08" y="86.40" incLanes=":A0_4_0" intLanes=":A0_9_0 :A0_9_1 :A0_15_0 :A0_c0_0 :A0_c1_0"/>
    <junction id=":A0_19_0" type="internal" x="85.44" y="80.89" incLanes=":A0_7_0 left0A0_1 left0A0_2" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_9_0 :A0_9_1 :A0_11_0 :A0_12_0 :A0_13_0 :A0_13_1 :A0_c1_0 :A0_c2_0"/>
    <junction id=":A0_20_0" type="internal" x="86.40" y="73.92" incLanes=":A0_8_0" intLanes=":A0_3_0 :A0_13_0 :A0_13_1 :A0_c1_0 :A0_c2_0"/>
    <junction id=":A0_21_0" type="internal" x="80.89" y="74.56" incLanes=":A0_11_0 A1A0_1 A1A0_2" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_5_0 :A0_5_1 :A0_7_0 :A0_13_0 :A0_13_1 :A0_15_0 :A0_c2_0 :A0_c3_0"/>
    <junction id=":A0_22_0" type="internal" x="73.92" y="73.60" incLanes=":A0_12_0" intLanes=":A0_1_0 :A0_1_1 :A0_7_0 :A0_c2_0 :A0_c3_0"/>
    <junction id=":A0_23_0" type="internal" x="74.56" y="79.11" incLanes=":A0_15_0 B0A0_1 B0A0_2" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_9_0 :A0_9_1 :A0_11_0 :A0_c0_0 :A0_c3_0"/>
    <junction id=":A1_16_0" type="internal" x="73.60" y="236.08" incLanes=":A1_0_0" intLanes=":A1_5_0 :A1_5_1 :A1_11_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A1_17_0" type="internal" x="79.11" y="235.44" incLanes=":A1_3_0 A0A1_1 A0A1_2" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_18_0" type="internal" x="86.08" y="236.40" incLanes=":A1_4_0" intLanes=":A1_9_0 :A1_9_1 :A1_15_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_19_0" type="internal" x="85.44" y="230.89" incLanes=":A1_7_0 left1A1_1 left1A1_2" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_20_0" type="internal" x="86.40" y="223.92" incLanes=":A1_8_0" intLanes=":A1_3_0 :A1_13_0 :A1_13_1 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_21_0" type="internal" x="80.89" y="224.56" incLanes=":A1_11_0 A2A1_1 A2A1_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_22_0" type="internal" x="73.92" y="223.60" incLanes=":A1_12_0" intLanes=":A1_1_0 :A1_1_1 :A1_7_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_23_0" type="internal" x="74.56" y="229.11" incLanes=":A1_15_0 B1A1_1 B1A1_2" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_9_0 :A1_9_1 :A1_11_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A2_16_0" type="internal" x="73.60" y="386.08" incLanes=":A2_0_0" intLanes=":A2_5_0 :A2_5_1 :A2_11_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A2_17_0" type="internal" x="79.11" y="385.44" incLanes=":A2_3_0 A1A2_1 A1A2_2" intLanes=":A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_13_0 :A2_13_1 :A2_15_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_18_0" type="internal" x="86.08" y="386.40" incLanes=":A2_4_0" intLanes=":A2_9_0 :A2_9_1 :A2_15_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_19_0" type="internal" x="85.44" y="380.89" incLanes=":A2_7_0 left2A2_1 left2A2_2" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_9_0 :A2_9_1 :A2_11_0 :A2_12_0 :A2_13_0 :A2_13_1 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_20_0" type="internal" x="86.40" y="373.92" incLanes=":A2_8_0" intLanes=":A2_3_0 :A2_13_0 :A2_13_1 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_21_0" type="internal" x="80.89" y="374.56" incLanes=":A2_11_0 A3A2_1 A3A2_2" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_5_0 :A2_5_1 :A2_7_0 :A2_13_0 :A2_13_1 :A2_15_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_22_0" type="internal" x="73.92" y="373.60" incLanes=":A2_12_0" intLanes=":A2_1_0 :A2_1_1 :A2_7_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_23_0" type="internal" x="74.56" y="379.11" incLanes=":A2_15_0 B2A2_1 B2A2_2" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_9_0 :A2_9_1 :A2_11_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A3_16_0" type="internal" x="73.60" y="536.08" incLanes=":A3_0_0" intLanes=":A3_5_0 :A3_5_1 :A3_11_0 :A3_c0_0 :A3_c3_0"/>
    <junction id=":A3_17_0" type="internal" x="79.11" y="535.44" incLanes=":A3_3_0 A2A3_1 A2A3_2" intLanes=":A3_5_0 :A3_5_1 :A3_7_0 :A3_8_0 :A3_9_0 :A3_9_1 :A3_13_0 :A3_13_1 :A3_15_0 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_18_0" type="internal" x="86.08" y="536.40" incLanes=":A3_4_0" intLanes=":A3_9_0 :A3_9_1 :A3_15_0 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_19_0" type="internal" x="85.44" y="530.89" incLanes=":A3_7_0 left3A3_1 left3A3_2" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_9_0 :A3_9_1 :A3_11_0 :A3_12_0 :A3_13_0 :A3_13_1 :A3_c1_0 :A3_c2_0"/>
    <junction id=":A3_20_0" type="internal" x="86.40" y="523.92" incLanes=":A3_8_0" intLanes=":A3_3_0 :A3_13_0 :A3_13_1 :A3_c1_0 :A3_c2_0"/>
    <junction id=":A3_21_0" type="internal" x="80.89" y="524.56" incLanes=":A3_11_0 A4A3_1 A4A3_2" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_5_0 :A3_5_1 :A3_7_0 :A3_13_0 :A3_13_1 :A3_15_0 :A3_c2_0 :A3_c3_0"/>
    <junction id=":A3_22_0" type="internal" x="73.92" y="523.60" incLanes=":A3_12_0" intLanes=":A3_1_0 :A3_1_1 :A3_7_0 :A3_c2_0 :A3_c3_0"/>
    <junction id=":A3_23_0" type="internal" x="74.56" y="529.11" incLanes=":A3_15_0 B3A3_1 B3A3_2" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_4_0 :A3_5_0 :A3_5_1 :A3_9_0 :A3_9_1 :A3_11_0 :A3_c0_0 :A3_c3_0"/>
    <junction id=":A4_16_0" type="internal" x="73.60" y="686.08" incLanes=":A4_0_0" intLanes=":A4_5_0 :A4_5_1 :A4_11_0 :A4_c0_0 :A4_c3_0"/>
    <junction id=":A4_17_0" type="internal" x="79.11" y="685.44" incLanes=":A4_3_0 A3A4_1 A3A4_2" intLanes=":A4_5_0 :A4_5_1 :A4_7_0 :A4_8_0 :A4_9_0 :A4_9_1 :A4_13_0 :A4_13_1 :A4_15_0 :A4_c0_0 :A4_c1_0"/>
    <junction id=":A4_18_0" type="internal" x="86.08" y="686.40" incLanes=":A4_4_0" intLanes=":A4_9_0 :A4_9_1 :A4_15_0 :A4_c0_0 :A4_c1_0"/>
    <junction id=":A4_19_0" type="internal" x="85.44" y="680.89" incLanes=":A4_7_0 left4A4_1 left4A4_2" intLanes=":A4_1_0 :A4_1_1 :A4_3_0 :A4_9_0 :A4_9_1 :A4_11_0 :A4_12_0 :A4_13_0 :A4_13_1 :A4_c1_0 :A4_c2_0"/>
    <junction id=":A4_20_0" type="internal" x="86.40" y="673.92" incLanes=":A4_8_0" intLanes=":A4_3_0 :A4_13_0 :A4_13_1 :A4_c1_0 :A4_c2_0"/>
    <junction id=":A4_21_0" type="internal" x="80.89" y="674.56" incLanes=":A4_11_0 top0A4_1 top0A4_2" intLanes=":A4_0_0 :A4_1_0 :A4_1_1 :A4_5_0 :A4_5_1 :A4_7_0 :A4_13_0 :A4_13_1 :A4_15_0 :A4_c2_0 :A4_c3_0"/>
    <junction id=":A4_22_0" type="internal" x="73.92" y="673.60" incLanes=":A4_12_0" intLanes=":A4_1_0 :A4_1_1 :A4_7_0 :A4_c2_0 :A4_c3_0"/>
    <junction id=":A4_23_0" type="internal" x="74.56" y="679.11" incLanes=":A4_15_0 B4A4_1 B4A4_2" intLanes=":A4_1_0 :A4_1_1 :A4_3_0 :A4_4_0 :A4_5_0 :A4_5_1 :A4_9_0 :A4_9_1 :A4_11_0 :A4_c0_0 :A4_c3_0"/>
    <junction id=":B0_16_0" type="internal" x="223.60" y="86.08" incLanes=":B0_0_0" intLanes=":B0_5_0 :B0_5_1 :B0_11_0 :B0_c0_0 :B0_c3_0"/>
    <junction id=":B0_17_0" type="internal" x="229.11" y="85.44" incLanes=":B0_3_0 bottom1B0_1 bottom1B0_2" intLanes=":B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_13_0 :B0_13_1 :B0_15_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_18_0" type="internal" x="236.08" y="86.40" incLanes=":B0_4_0" intLanes=":B0_9_0 :B0_9_1 :B0_15_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_19_0" type="internal" x="235.44" y="80.89" incLanes=":B0_7_0 A0B0_1 A0B0_2" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_9_0 :B0_9_1 :B0_11_0 :B0_12_0 :B0_13_0 :B0_13_1 :B0_c1_0 :B0_c2_0"/>
    <junction id=":B0_20_0" type="internal" x="236.40" y="73.92" incLanes=":B0_8_0" intLanes=":B0_3_0 :B0_13_0 :B0_13_1 :B0_c1_0 :B0_c2_0"/>
    <junction id=":B0_21_0" type="internal" x="230.89" y="74.56" incLanes=":B0_11_0 B1B0_1 B1B0_2" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_5_0 :B0_5_1 :B0_7_0 :B0_13_0 :B0_13_1 :B0_15_0 :B0_c2_0 :B0_c3_0"/>
    <junction id=":B0_22_0" type="internal" x="223.92" y="73.60" incLanes=":B0_12_0" intLanes=":B0_1_0 :B0_1_1 :B0_7_0 :B0_c2_0 :B0_c3_0"/>
    <junction id=":B0_23_0" type="internal" x="224.56" y="79.11" incLanes=":B0_15_0 C0B0_1 C0B0_2" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_9_0 :B0_9_1 :B0_11_0 :B0_c0_0 :B0_c3_0"/>
    <junction id=":B1_16_0" type="internal" x="223.60" y="236.08" incLanes=":B1_0_0" intLanes=":B1_5_0 :B1_5_1 :B1_11_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_17_0" type="internal" x="229.11" y="235.44" incLanes=":B1_3_0 B0B1_1 B0B1_2" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_18_0" type="internal" x="236.08" y="236.40" incLanes=":B1_4_0" intLanes=":B1_9_0 :B1_9_1 :B1_15_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_19_0" type="internal" x="235.44" y="230.89" incLanes=":B1_7_0 A1B1_1 A1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_20_0" type="internal" x="236.40" y="223.92" incLanes=":B1_8_0" intLanes=":B1_3_0 :B1_13_0 :B1_13_1 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_21_0" type="internal" x="230.89" y="224.56" incLanes=":B1_11_0 B2B1_1 B2B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_22_0" type="internal" x="223.92" y="223.60" incLanes=":B1_12_0" intLanes=":B1_1_0 :B1_1_1 :B1_7_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_23_0" type="internal" x="224.56" y="229.11" incLanes=":B1_15_0 C1B1_1 C1B1_2" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_16_0" type="internal" x="223.60" y="386.08" incLanes=":B2_0_0" intLanes=":B2_5_0 :B2_5_1 :B2_11_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_17_0" type="internal" x="229.11" y="385.44" incLanes=":B2_3_0 B1B2_1 B1B2_2" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_18_0" type="internal" x="236.08" y="386.40" incLanes=":B2_4_0" intLanes=":B2_9_0 :B2_9_1 :B2_15_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_19_0" type="internal" x="235.44" y="380.89" incLanes=":B2_7_0 A2B2_1 A2B2_2" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_20_0" type="internal" x="236.40" y="373.92" incLanes=":B2_8_0" intLanes=":B2_3_0 :B2_13_0 :B2_13_1 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_21_0" type="internal" x="230.89" y="374.56" incLanes=":B2_11_0 B3B2_1 B3B2_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_22_0" type="internal" x="223.92" y="373.60" incLanes=":B2_12_0" intLanes=":B2_1_0 :B2_1_1 :B2_7_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_23_0" type="internal" x="224.56" y="379.11" incLanes=":B2_15_0 C2B2_1 C2B2_2" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B3_16_0" type="internal" x="223.60" y="536.08" incLanes=":B3_0_0" intLanes=":B3_5_0 :B3_5_1 :B3_11_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B3_17_0" type="internal" x="229.11" y="535.44" incLanes=":B3_3_0 B2B3_1 B2B3_2" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_13_0 :B3_13_1 :B3_15_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_18_0" type="internal" x="236.08" y="536.40" incLanes=":B3_4_0" intLanes=":B3_9_0 :B3_9_1 :B3_15_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_19_0" type="internal" x="235.44" y="530.89" incLanes=":B3_7_0 A3B3_1 A3B3_2" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_9_0 :B3_9_1 :B3_11_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_20_0" type="internal" x="236.40" y="523.92" incLanes=":B3_8_0" intLanes=":B3_3_0 :B3_13_0 :B3_13_1 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_21_0" type="internal" x="230.89" y="524.56" incLanes=":B3_11_0 B4B3_1 B4B3_2" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_22_0" type="internal" x="223.92" y="523.60" incLanes=":B3_12_0" intLanes=":B3_1_0 :B3_1_1 :B3_7_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_23_0" type="internal" x="224.56" y="529.11" incLanes=":B3_15_0 C3B3_1 C3B3_2" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_9_0 :B3_9_1 :B3_11_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B4_16_0" type="internal" x="223.60" y="686.08" incLanes=":B4_0_0" intLanes=":B4_5_0 :B4_5_1 :B4_11_0 :B4_c0_0 :B4_c3_0"/>
    <junction id=":B4_17_0" type="internal" x="229.11" y="685.44" incLanes=":B4_3_0 B3B4_1 B3B4_2" intLanes=":B4_5_0 :B4_5_1 :B4_7_0 :B4_8_0 :B4_9_0 :B4_9_1 :B4_13_0 :B4_13_1 :B4_15_0 :B4_c0_0 :B4_c1_0"/>
    <junction id=":B4_18_0" type="internal" x="236.08" y="686.40" incLanes=":B4_4_0" intLanes=":B4_9_0 :B4_9_1 :B4_15_0 :B4_c0_0 :B4_c1_0"/>
    <junction id=":B4_19_0" type="internal" x="235.44" y="680.89" incLanes=":B4_7_0 A4B4_1 A4B4_2" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_9_0 :B4_9_1 :B4_11_0 :B4_12_0 :B4_13_0 :B4_13_1 :B4_c1_0 :B4_c2_0"/>
    <junction id=":B4_20_0" type="internal" x="236.40" y="673.92" incLanes=":B4_8_0" intLanes=":B4_3_0 :B4_13_0 :B4_13_1 :B4_c1_0 :B4_c2_0"/>
    <junction id=":B4_21_0" type="internal" x="230.89" y="674.56" incLanes=":B4_11_0 top1B4_1 top1B4_2" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_5_0 :B4_5_1 :B4_7_0 :B4_13_0 :B4_13_1 :B4_15_0 :B4_c2_0 :B4_c3_0"/>
    <junction id=":B4_22_0" type="internal" x="223.92" y="673.60" incLanes=":B4_12_0" intLanes=":B4_1_0 :B4_1_1 :B4_7_0 :B4_c2_0 :B4_c3_0"/>
    <junction id=":B4_23_0" type="internal" x="224.56" y="679.11" incLanes=":B4_15_0 C4B4_1 C4B4_2" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_9_0 :B4_9_1 :B4_11_0 :B4_c0_0 :B4_c3_0"/>
    <junction id=":C0_16_0" type="internal" x="373.60" y="86.08" incLanes=":C0_0_0" intLanes=":C0_5_0 :C0_5_1 :C0_11_0 :C0_c0_0 :C0_c3_0"/>
    <junction id=":C0_17_0" type="internal" x="379.11" y="85.44" incLanes=":C0_3_0 bottom2C0_1 bottom2C0_2" intLanes=":C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_13_0 :C0_13_1 :C0_15_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_18_0" type="internal" x="386.08" y="86.40" incLanes=":C0_4_0" intLanes=":C0_9_0 :C0_9_1 :C0_15_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_19_0" type="internal" x="385.44" y="80.89" incLanes=":C0_7_0 B0C0_1 B0C0_2" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_9_0 :C0_9_1 :C0_11_0 :C0_12_0 :C0_13_0 :C0_13_1 :C0_c1_0 :C0_c2_0"/>
    <junction id=":C0_20_0" type="internal" x="386.40" y="73.92" incLanes=":C0_8_0" intLanes=":C0_3_0 :C0_13_0 :C0_13_1 :C0_c1_0 :C0_c2_0"/>
    <junction id=":C0_21_0" type="internal" x="380.89" y="74.56" incLanes=":C0_11_0 C1C0_1 C1C0_2" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_5_0 :C0_5_1 :C0_7_0 :C0_13_0 :C0_13_1 :C0_15_0 :C0_c2_0 :C0_c3_0"/>
    <junction id=":C0_22_0" type="internal" x="373.92" y="73.60" incLanes=":C0_12_0" intLanes=":C0_1_0 :C0_1_1 :C0_7_0 :C0_c2_0 :C0_c3_0"/>
    <junction id=":C0_23_0" type="internal" x="374.56" y="79.11" incLanes=":C0_15_0 D0C0_1 D0C0_2" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_9_0 :C0_9_1 :C0_11_0 :C0_c0_0 :C0_c3_0"/>
    <junction id=":C1_16_0" type="internal" x="373.60" y="236.08" incLanes=":C1_0_0" intLanes=":C1_5_0 :C1_5_1 :C1_11_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_17_0" type="internal" x="379.11" y="235.44" incLanes=":C1_3_0 C0C1_1 C0C1_2" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_18_0" type="internal" x="386.08" y="236.40" incLanes=":C1_4_0" intLanes=":C1_9_0 :C1_9_1 :C1_15_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_19_0" type="internal" x="385.44" y="230.89" incLanes=":C1_7_0 B1C1_1 B1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_20_0" type="internal" x="386.40" y="223.92" incLanes=":C1_8_0" intLanes=":C1_3_0 :C1_13_0 :C1_13_1 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_21_0" type="internal" x="380.89" y="224.56" incLanes=":C1_11_0 C2C1_1 C2C1_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_22_0" type="internal" x="373.92" y="223.60" incLanes=":C1_12_0" intLanes=":C1_1_0 :C1_1_1 :C1_7_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_23_0" type="internal" x="374.56" y="229.11" incLanes=":C1_15_0 D1C1_1 D1C1_2" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C2_16_0" type="internal" x="373.60" y="386.08" incLanes=":C2_0_0" intLanes=":C2_5_0 :C2_5_1 :C2_11_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_17_0" type="internal" x="379.11" y="385.44" incLanes=":C2_3_0 C1C2_1 C1C2_2" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_18_0" type="internal" x="386.08" y="386.40" incLanes=":C2_4_0" intLanes=":C2_9_0 :C2_9_1 :C2_15_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_19_0" type="internal" x="385.44" y="380.89" incLanes=":C2_7_0 B2C2_1 B2C2_2" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_20_0" type="internal" x="386.40" y="373.92" incLanes=":C2_8_0" intLanes=":C2_3_0 :C2_13_0 :C2_13_1 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_21_0" type="internal" x="380.89" y="374.56" incLanes=":C2_11_0 C3C2_1 C3C2_2" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_22_0" type="internal" x="373.92" y="373.60" incLanes=":C2_12_0" intLanes=":C2_1_0 :C2_1_1 :C2_7_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_23_0" type="internal" x="374.56" y="379.11" incLanes=":C2_15_0 D2C2_1 D2C2_2" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C3_16_0" type="internal" x="373.60" y="536.08" incLanes=":C3_0_0" intLanes=":C3_5_0 :C3_5_1 :C3_11_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C3_17_0" type="internal" x="379.11" y="535.44" incLanes=":C3_3_0 C2C3_1 C2C3_2" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_13_0 :C3_13_1 :C3_15_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_18_0" type="internal" x="386.08" y="536.40" incLanes=":C3_4_0" intLanes=":C3_9_0 :C3_9_1 :C3_15_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_19_0" type="internal" x="385.44" y="530.89" incLanes=":C3_7_0 B3C3_1 B3C3_2" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_9_0 :C3_9_1 :C3_11_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_20_0" type="internal" x="386.40" y="523.92" incLanes=":C3_8_0" intLanes=":C3_3_0 :C3_13_0 :C3_13_1 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_21_0" type="internal" x="380.89" y="524.56" incLanes=":C3_11_0 C4C3_1 C4C3_2" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_22_0" type="internal" x="373.92" y="523.60" incLanes=":C3_12_0" intLanes=":C3_1_0 :C3_1_1 :C3_7_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_23_0" type="internal" x="374.56" y="529.11" incLanes=":C3_15_0 D3C3_1 D3C3_2" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_9_0 :C3_9_1 :C3_11_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C4_16_0" type="internal" x="373.60" y="686.08" incLanes=":C4_0_0" intLanes=":C4_5_0 :C4_5_1 :C4_11_0 :C4_c0_0 :C4_c3_0"/>
    <junction id=":C4_17_0" type="internal" x="379.11" y="685.44" incLanes=":C4_3_0 C3C4_1 C3C4_2" intLanes=":C4_5_0 :C4_5_1 :C4_7_0 :C4_8_0 :C4_9_0 :C4_9_1 :C4_13_0 :C4_13_1 :C4_15_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_18_0" type="internal" x="386.08" y="686.40" incLanes=":C4_4_0" intLanes=":C4_9_0 :C4_9_1 :C4_15_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_19_0" type="internal" x="385.44" y="680.89" incLanes=":C4_7_0 B4C4_1 B4C4_2" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_9_0 :C4_9_1 :C4_11_0 :C4_12_0 :C4_13_0 :C4_13_1 :C4_c1_0 :C4_c2_0"/>
    <junction id=":C4_20_0" type="internal" x="386.40" y="673.92" incLanes=":C4_8_0" intLanes=":C4_3_0 :C4_13_0 :C4_13_1 :C4_c1_0 :C4_c2_0"/>
    <junction id=":C4_21_0" type="internal" x="380.89" y="674.56" incLanes=":C4_11_0 top2C4_1 top2C4_2" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_5_0 :C4_5_1 :C4_7_0 :C4_13_0 :C4_13_1 :C4_15_0 :C4_c2_0 :C4_c3_0"/>
    <junction id=":C4_22_0" type="internal" x="373.92" y="673.60" incLanes=":C4_12_0" intLanes=":C4_1_0 :C4_1_1 :C4_7_0 :C4_c2_0 :C4_c3_0"/>
    <junction id=":C4_23_0" type="internal" x="374.56" y="679.11" incLanes=":C4_15_0 D4C4_1 D4C4_2" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_9_0 :C4_9_1 :C4_11_0 :C4_c0_0 :C4_c3_0"/>
    <junction id=":D0_16_0" type="internal" x="523.60" y="86.08" incLanes=":D0_0_0" intLanes=":D0_5_0 :D0_5_1 :D0_11_0 :D0_c0_0 :D0_c3_0"/>
    <junction id=":D0_17_0" type="internal" x="529.11" y="85.44" incLanes=":D0_3_0 bottom3D0_1 bottom3D0_2" intLanes=":D0_5_0 :D0_5_1 :D0_7_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_13_0 :D0_13_1 :D0_15_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_18_0" type="internal" x="536.08" y="86.40" incLanes=":D0_4_0" intLanes=":D0_9_0 :D0_9_1 :D0_15_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_19_0" type="internal" x="535.44" y="80.89" incLanes=":D0_7_0 C0D0_1 C0D0_2" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_9_0 :D0_9_1 :D0_11_0 :D0_12_0 :D0_13_0 :D0_13_1 :D0_c1_0 :D0_c2_0"/>
    <junction id=":D0_20_0" type="internal" x="536.40" y="73.92" incLanes=":D0_8_0" intLanes=":D0_3_0 :D0_13_0 :D0_13_1 :D0_c1_0 :D0_c2_0"/>
    <junction id=":D0_21_0" type="internal" x="530.89" y="74.56" incLanes=":D0_11_0 D1D0_1 D1D0_2" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_5_0 :D0_5_1 :D0_7_0 :D0_13_0 :D0_13_1 :D0_15_0 :D0_c2_0 :D0_c3_0"/>
    <junction id=":D0_22_0" type="internal" x="523.92" y="73.60" incLanes=":D0_12_0" intLanes=":D0_1_0 :D0_1_1 :D0_7_0 :D0_c2_0 :D0_c3_0"/>
    <junction id=":D0_23_0" type="internal" x="524.56" y="79.11" incLanes=":D0_15_0 E0D0_1 E0D0_2" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_9_0 :D0_9_1 :D0_11_0 :D0_c0_0 :D0_c3_0"/>
    <junction id=":D1_16_0" type="internal" x="523.60" y="236.08" incLanes=":D1_0_0" intLanes=":D1_5_0 :D1_5_1 :D1_11_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D1_17_0" type="internal" x="529.11" y="235.44" incLanes=":D1_3_0 D0D1_1 D0D1_2" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_18_0" type="internal" x="536.08" y="236.40" incLanes=":D1_4_0" intLanes=":D1_9_0 :D1_9_1 :D1_15_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_19_0" type="internal" x="535.44" y="230.89" incLanes=":D1_7_0 C1D1_1 C1D1_2" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_9_0 :D1_9_1 :D1_11_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_20_0" type="internal" x="536.40" y="223.92" incLanes=":D1_8_0" intLanes=":D1_3_0 :D1_13_0 :D1_13_1 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_21_0" type="internal" x="530.89" y="224.56" incLanes=":D1_11_0 D2D1_1 D2D1_2" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_22_0" type="internal" x="523.92" y="223.60" incLanes=":D1_12_0" intLanes=":D1_1_0 :D1_1_1 :D1_7_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_23_0" type="internal" x="524.56" y="229.11" incLanes=":D1_15_0 E1D1_1 E1D1_2" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_9_0 :D1_9_1 :D1_11_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D2_16_0" type="internal" x="523.60" y="386.08" incLanes=":D2_0_0" intLanes=":D2_5_0 :D2_5_1 :D2_11_0 :D2_c0_0 :D2_c3_0"/>
    <junction id=":D2_17_0" type="internal" x="529.11" y="385.44" incLanes=":D2_3_0 D1D2_1 D1D2_2" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_18_0" type="internal" x="536.08" y="386.40" incLanes=":D2_4_0" intLanes=":D2_9_0 :D2_9_1 :D2_15_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_19_0" type="internal" x="535.44" y="380.89" incLanes=":D2_7_0 C2D2_1 C2D2_2" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_9_0 :D2_9_1 :D2_11_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_20_0" type="internal" x="536.40" y="373.92" incLanes=":D2_8_0" intLanes=":D2_3_0 :D2_13_0 :D2_13_1 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_21_0" type="internal" x="530.89" y="374.56" incLanes=":D2_11_0 D3D2_1 D3D2_2" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0 :D2_c2_0 :D2_c3_0"/>
    <junction id=":D2_22_0" type="internal" x="523.92" y="373.60" incLanes=":D2_12_0" intLanes=":D2_1_0 :D2_1_1 :D2_7_0 :D2_c2_0 :D2_c3_0"/>
    <junction id=":D2_23_0" type="internal" x="524.56" y="379.11" incLanes=":D2_15_0 E2D2_1 E2D2_2" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_9_0 :D2_9_1 :D2_11_0 :D2_c0_0 :D2_c3_0"/>
    <junction id=":D3_16_0" type="internal" x="523.60" y="536.08" incLanes=":D3_0_0" intLanes=":D3_5_0 :D3_5_1 :D3_11_0 :D3_c0_0 :D3_c3_0"/>
    <junction id=":D3_17_0" type="internal" x="529.11" y="535.44" incLanes=":D3_3_0 D2D3_1 D2D3_2" intLanes=":D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_13_0 :D3_13_1 :D3_15_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_18_0" type="internal" x="536.08" y="536.40" incLanes=":D3_4_0" intLanes=":D3_9_0 :D3_9_1 :D3_15_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_19_0" type="internal" x="535.44" y="530.89" incLanes=":D3_7_0 C3D3_1 C3D3_2" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_9_0 :D3_9_1 :D3_11_0 :D3_12_0 :D3_13_0 :D3_13_1 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_20_0" type="internal" x="536.40" y="523.92" incLanes=":D3_8_0" intLanes=":D3_3_0 :D3_13_0 :D3_13_1 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_21_0" type="internal" x="530.89" y="524.56" incLanes=":D3_11_0 D4D3_1 D4D3_2" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_5_0 :D3_5_1 :D3_7_0 :D3_13_0 :D3_13_1 :D3_15_0 :D3_c2_0 :D3_c3_0"/>
    <junction id=":D3_22_0" type="internal" x="523.92" y="523.60" incLanes=":D3_12_0" intLanes=":D3_1_0 :D3_1_1 :D3_7_0 :D3_c2_0 :D3_c3_0"/>
    <junction id=":D3_23_0" type="internal" x="524.56" y="529.11" incLanes=":D3_15_0 E3D3_1 E3D3_2" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_9_0 :D3_9_1 :D3_11_0 :D3_c0_0 :D3_c3_0"/>
    <junction id=":D4_16_0" type="internal" x="523.60" y="686.08" incLanes=":D4_0_0" intLanes=":D4_5_0 :D4_5_1 :D4_11_0 :D4_c0_0 :D4_c3_0"/>
    <junction id=":D4_17_0" type="internal" x="529.11" y="685.44" incLanes=":D4_3_0 D3D4_1 D3D4_2" intLanes=":D4_5_0 :D4_5_1 :D4_7_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_13_0 :D4_13_1 :D4_15_0 :D4_c0_0 :D4_c1_0"/>
    <junction id=":D4_18_0" type="internal" x="536.08" y="686.40" incLanes=":D4_4_0" intLanes=":D4_9_0 :D4_9_1 :D4_15_0 :D4_c0_0 :D4_c1_0"/>
    <junction id=":D4_19_0" type="internal" x="535.44" y="680.89" incLanes=":D4_7_0 C4D4_1 C4D4_2" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_9_0 :D4_9_1 :D4_11_0 :D4_12_0 :D4_13_0 :D4_13_1 :D4_c1_0 :D4_c2_0"/>
    <junction id=":D4_20_0" type="internal" x="536.40" y="673.92" incLanes=":D4_8_0" intLanes=":D4_3_0 :D4_13_0 :D4_13_1 :D4_c1_0 :D4_c2_0"/>
    <junction id=":D4_21_0" type="internal" x="530.89" y="674.56" incLanes=":D4_11_0 top3D4_1 top3D4_2" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_5_0 :D4_5_1 :D4_7_0 :D4_13_0 :D4_13_1 :D4_15_0 :D4_c2_0 :D4_c3_0"/>
    <junction id=":D4_22_0" type="internal" x="523.92" y="673.60" incLanes=":D4_12_0" intLanes=":D4_1_0 :D4_1_1 :D4_7_0 :D4_c2_0 :D4_c3_0"/>
    <junction id=":D4_23_0" type="internal" x="524.56" y="679.11" incLanes=":D4_15_0 E4D4_1 E4D4_2" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_9_0 :D4_9_1 :D4_11_0 :D4_c0_0 :D4_c3_0"/>
    <junction id=":E0_16_0" type="internal" x="673.60" y="86.08" incLanes=":E0_0_0" intLanes=":E0_5_0 :E0_5_1 :E0_11_0 :E0_c0_0 :E0_c3_0"/>
    <junction id=":E0_17_0" type="internal" x="679.11" y="85.44" incLanes=":E0_3_0 bottom4E0_1 bottom4E0_2" intLanes=":E0_5_0 :E0_5_1 :E0_7_0 :E0_8_0 :E0_9_0 :E0_9_1 :E0_13_0 :E0_13_1 :E0_15_0 :E0_c0_0 :E0_c1_0"/>
    <junction id=":E0_18_0" type="internal" x="686.08" y="86.40" incLanes=":E0_4_0" intLanes=":E0_9_0 :E0_9_1 :E0_15_0 :E0_c0_0 :E0_c1_0"/>
    <junction id=":E0_19_0" type="internal" x="685.44" y="80.89" incLanes=":E0_7_0 D0E0_1 D0E0_2" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_9_0 :E0_9_1 :E0_11_0 :E0_12_0 :E0_13_0 :E0_13_1 :E0_c1_0 :E0_c2_0"/>
    <junction id=":E0_20_0" type="internal" x="686.40" y="73.92" incLanes=":E0_8_0" intLanes=":E0_3_0 :E0_13_0 :E0_13_1 :E0_c1_0 :E0_c2_0"/>
    <junction id=":E0_21_0" type="internal" x="680.89" y="74.56" incLanes=":E0_11_0 E1E0_1 E1E0_2" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_5_0 :E0_5_1 :E0_7_0 :E0_13_0 :E0_13_1 :E0_15_0 :E0_c2_0 :E0_c3_0"/>
    <junction id=":E0_22_0" type="internal" x="673.92" y="73.60" incLanes=":E0_12_0" intLanes=":E0_1_0 :E0_1_1 :E0_7_0 :E0_c2_0 :E0_c3_0"/>
    <junction id=":E0_23_0" type="internal" x="674.56" y="79.11" incLanes=":E0_15_0 right0E0_1 right0E0_2" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_4_0 :E0_5_0 :E0_5_1 :E0_9_0 :E0_9_1 :E0_11_0 :E0_c0_0 :E0_c3_0"/>
    <junction id=":E1_16_0" type="internal" x="673.60" y="236.08" incLanes=":E1_0_0" intLanes=":E1_5_0 :E1_5_1 :E1_11_0 :E1_c0_0 :E1_c3_0"/>
    <junction id=":E1_17_0" type="internal" x="679.11" y="235.44" incLanes=":E1_3_0 E0E1_1 E0E1_2" intLanes=":E1_5_0 :E1_5_1 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_13_0 :E1_13_1 :E1_15_0 :E1_c0_0 :E1_c1_0"/>
    <junction id=":E1_18_0" type="internal" x="686.08" y="236.40" incLanes=":E1_4_0" intLanes=":E1_9_0 :E1_9_1 :E1_15_0 :E1_c0_0 :E1_c1_0"/>
    <junction id=":E1_19_0" type="internal" x="685.44" y="230.89" incLanes=":E1_7_0 D1E1_1 D1E1_2" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_9_0 :E1_9_1 :E1_11_0 :E1_12_0 :E1_13_0 :E1_13_1 :E1_c1_0 :E1_c2_0"/>
    <junction id=":E1_20_0" type="internal" x="686.40" y="223.92" incLanes=":E1_8_0" intLanes=":E1_3_0 :E1_13_0 :E1_13_1 :E1_c1_0 :E1_c2_0"/>
    <junction id=":E1_21_0" type="internal" x="680.89" y="224.56" incLanes=":E1_11_0 E2E1_1 E2E1_2" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_5_0 :E1_5_1 :E1_7_0 :E1_13_0 :E1_13_1 :E1_15_0 :E1_c2_0 :E1_c3_0"/>
    <junction id=":E1_22_0" type="internal" x="673.92" y="223.60" incLanes=":E1_12_0" intLanes=":E1_1_0 :E1_1_1 :E1_7_0 :E1_c2_0 :E1_c3_0"/>
    <junction id=":E1_23_0" type="internal" x="674.56" y="229.11" incLanes=":E1_15_0 right1E1_1 right1E1_2" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_9_0 :E1_9_1 :E1_11_0 :E1_c0_0 :E1_c3_0"/>
    <junction id=":E2_16_0" type="internal" x="673.60" y="386.08" incLanes=":E2_0_0" intLanes=":E2_5_0 :E2_5_1 :E2_11_0 :E2_c0_0 :E2_c3_0"/>
    <junction id=":E2_17_0" type="internal" x="679.11" y="385.44" incLanes=":E2_3_0 E1E2_1 E1E2_2" intLanes=":E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_13_0 :E2_13_1 :E2_15_0 :E2_c0_0 :E2_c1_0"/>
    <junction id=":E2_18_0" type="internal" x="686.08" y="386.40" incLanes=":E2_4_0" intLanes=":E2_9_0 :E2_9_1 :E2_15_0 :E2_c0_0 :E2_c1_0"/>
    <junction id=":E2_19_0" type="internal" x="685.44" y="380.89" incLanes=":E2_7_0 D2E2_1 D2E2_2" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_9_0 :E2_9_1 :E2_11_0 :E2_12_0 :E2_13_0 :E2_13_1 :E2_c1_0 :E2_c2_0"/>
    <junction id=":E2_20_0" type="internal" x="686.40" y="373.92" incLanes=":E2_8_0" intLanes=":E2_3_0 :E2_13_0 :E2_13_1 :E2_c1_0 :E2_c2_0"/>
    <junction id=":E2_21_0" type="internal" x="680.89" y="374.56" incLanes=":E2_11_0 E3E2_1 E3E2_2" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_5_0 :E2_5_1 :E2_7_0 :E2_13_0 :E2_13_1 :E2_15_0 :E2_c2_0 :E2_c3_0"/>
    <junction id=":E2_22_0" type="internal" x="673.92" y="373.60" incLanes=":E2_12_0" intLanes=":E2_1_0 :E2_1_1 :E2_7_0 :E2_c2_0 :E2_c3_0"/>
    <junction id=":E2_23_0" type="internal" x="674.56" y="379.11" incLanes=":E2_15_0 right2E2_1 right2E2_2" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_9_0 :E2_9_1 :E2_11_0 :E2_c0_0 :E2_c3_0"/>
    <junction id=":E3_16_0" type="internal" x="673.60" y="536.08" incLanes=":E3_0_0" intLanes=":E3_5_0 :E3_5_1 :E3_11_0 :E3_c0_0 :E3_c3_0"/>
    <junction id=":E3_17_0" type="internal" x="679.11" y="535.44" incLanes=":E3_3_0 E2E3_1 E2E3_2" intLanes=":E3_5_0 :E3_5_1 :E3_7_0 :E3_8_0 :E3_9_0 :E3_9_1 :E3_13_0 :E3_13_1 :E3_15_0 :E3_c0_0 :E3_c1_0"/>
    <junction id=":E3_18_0" type="internal" x="686.08" y="536.40" incLanes=":E3_4_0" intLanes=":E3_9_0 :E3_9_1 :E3_15_0 :E3_c0_0 :E3_c1_0"/>
    <junction id=":E3_19_0" type="internal" x="685.44" y="530.89" incLanes=":E3_7_0 D3E3_1 D3E3_2" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_9_0 :E3_9_1 :E3_11_0 :E3_12_0 :E3_13_0 :E3_13_1 :E3_c1_0 :E3_c2_0"/>
    <junction id=":E3_20_0" type="internal" x="686.40" y="523.92" incLanes=":E3_8_0" intLanes=":E3_3_0 :E3_13_0 :E3_13_1 :E3_c1_0 :E3_c2_0"/>
    <junction id=":E3_21_0" type="internal" x="680.89" y="524.56" incLanes=":E3_11_0 E4E3_1 E4E3_2" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_5_0 :E3_5_1 :E3_7_0 :E3_13_0 :E3_13_1 :E3_15_0 :E3_c2_0 :E3_c3_0"/>
    <junction id=":E3_22_0" type="internal" x="673.92" y="523.60" incLanes=":E3_12_0" intLanes=":E3_1_0 :E3_1_1 :E3_7_0 :E3_c2_0 :E3_c3_0"/>
    <junction id=":E3_23_0" type="internal" x="674.56" y="529.11" incLanes=":E3_15_0 right3E3_1 right3E3_2" intLanes=":E3_1_0 :E3_1_1 :E3_3_0 :E3_4_0 :E3_5_0 :E3_5_1 :E3_9_0 :E3_9_1 :E3_11_0 :E3_c0_0 :E3_c3_0"/>
    <junction id=":E4_16_0" type="internal" x="673.60" y="686.08" incLanes=":E4_0_0" intLanes=":E4_5_0 :E4_5_1 :E4_11_0 :E4_c0_0 :E4_c3_0"/>
    <junction id=":E4_17_0" type="internal" x="679.11" y="685.44" incLanes=":E4_3_0 E3E4_1 E3E4_2" intLanes=":E4_5_0 :E4_5_1 :E4_7_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_13_0 :E4_13_1 :E4_15_0 :E4_c0_0 :E4_c1_0"/>
    <junction id=":E4_18_0" type="internal" x="686.08" y="686.40" incLanes=":E4_4_0" intLanes=":E4_9_0 :E4_9_1 :E4_15_0 :E4_c0_0 :E4_c1_0"/>
    <junction id=":E4_19_0" type="internal" x="685.44" y="680.89" incLanes=":E4_7_0 D4E4_1 D4E4_2" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_9_0 :E4_9_1 :E4_11_0 :E4_12_0 :E4_13_0 :E4_13_1 :E4_c1_0 :E4_c2_0"/>
    <junction id=":E4_20_0" type="internal" x="686.40" y="673.92" incLanes=":E4_8_0" intLanes=":E4_3_0 :E4_13_0 :E4_13_1 :E4_c1_0 :E4_c2_0"/>
    <junction id=":E4_21_0" type="internal" x="680.89" y="674.56" incLanes=":E4_11_0 top4E4_1 top4E4_2" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_5_0 :E4_5_1 :E4_7_0 :E4_13_0 :E4_13_1 :E4_15_0 :E4_c2_0 :E4_c3_0"/>
    <junction id=":E4_22_0" type="internal" x="673.92" y="673.60" incLanes=":E4_12_0" intLanes=":E4_1_0 :E4_1_1 :E4_7_0 :E4_c2_0 :E4_c3_0"/>
    <junction id=":E4_23_0" type="internal" x="674.56" y="679.11" incLanes=":E4_15_0 right4E4_1 right4E4_2" intLanes=":E4_1_0 :E4_1_1 :E4_3_0 :E4_4_0 :E4_5_0 :E4_5_1 :E4_9_0 :E4_9_1 :E4_11_0 :E4_c0_0 :E4_c3_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="o"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="o"/>
    <connection from="A0A1" to="A1A2" fromLane="2" toLane="2" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="o"/>
    <connection from="A0A1" to="A1left1" fromLane="2" toLane="2" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="A0B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_12_0" tl="B0" linkIndex="12" dir="r" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_13_0" tl="B0" linkIndex="13" dir="s" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="2" toLane="2" via=":B0_13_1" tl="B0" linkIndex="14" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="2" toLane="2" via=":B0_15_0" tl="B0" linkIndex="15" dir="l" state="o"/>
    <connection from="A1A0" to="A0left0" fromLane="1" toLane="1" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="o"/>
    <connection from="A1A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="o"/>
    <connection from="A1A0" to="A0bottom0" fromLane="2" toLane="2" via=":A0_1_1" tl="A0" linkIndex="2" dir="s" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="2" toLane="2" via=":A0_3_0" tl="A0" linkIndex="3" dir="l" state="o"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_8_0" tl="A2" linkIndex="8" dir="r" state="o"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_9_0" tl="A2" linkIndex="9" dir="s" state="o"/>
    <connection from="A1A2" to="A2A3" fromLane="2" toLane="2" via=":A2_9_1" tl="A2" linkIndex="10" dir="s" state="o"/>
    <connection from="A1A2" to="A2left2" fromLane="2" toLane="2" via=":A2_11_0" tl="A2" linkIndex="11" dir="l" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A1left1" fromLane="1" toLane="1" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="2" toLane="2" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="o"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="2" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_8_0" tl="A3" linkIndex="8" dir="r" state="o"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_9_0" tl="A3" linkIndex="9" dir="s" state="o"/>
    <connection from="A2A3" to="A3A4" fromLane="2" toLane="2" via=":A3_9_1" tl="A3" linkIndex="10" dir="s" state="o"/>
    <connection from="A2A3" to="A3left3" fromLane="2" toLane="2" via=":A3_11_0" tl="A3" linkIndex="11" dir="l" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="2" toLane="2" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="2" toLane="2" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="A3A2" to="A2left2" fromLane="1" toLane="1" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="2" toLane="2" via=":A2_1_1" tl="A2" linkIndex="2" dir="s" state="o"/>
    <connection from="A3A2" to="A2B2" fromLane="2" toLane="2" via=":A2_3_0" tl="A2" linkIndex="3" dir="l" state="o"/>
    <connection from="A3A4" to="A4B4" fromLane="1" toLane="1" via=":A4_8_0" tl="A4" linkIndex="8" dir="r" state="o"/>
    <connection from="A3A4" to="A4top0" fromLane="1" toLane="1" via=":A4_9_0" tl="A4" linkIndex="9" dir="s" state="o"/>
    <connection from="A3A4" to="A4top0" fromLane="2" toLane="2" via=":A4_9_1" tl="A4" linkIndex="10" dir="s" state="o"/>
    <connection from="A3A4" to="A4left4" fromLane="2" toLane="2" via=":A4_11_0" tl="A4" linkIndex="11" dir="l" state="o"/>
    <connection from="A3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_12_0" tl="B3" linkIndex="12" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_13_0" tl="B3" linkIndex="13" dir="s" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="2" toLane="2" via=":B3_13_1" tl="B3" linkIndex="14" dir="s" state="o"/>
    <connection from="A3B3" to="B3B4" fromLane="2" toLane="2" via=":B3_15_0" tl="B3" linkIndex="15" dir="l" state="o"/>
    <connection from="A4A3" to="A3left3" fromLane="1" toLane="1" via=":A3_0_0" tl="A3" linkIndex="0" dir="r" state="o"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_1_0" tl="A3" linkIndex="1" dir="s" state="o"/>
    <connection from="A4A3" to="A3A2" fromLane="2" toLane="2" via=":A3_1_1" tl="A3" linkIndex="2" dir="s" state="o"/>
    <connection from="A4A3" to="A3B3" fromLane="2" toLane="2" via=":A3_3_0" tl="A3" linkIndex="3" dir="l" state="o"/>
    <connection from="A4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_12_0" tl="B4" linkIndex="12" dir="r" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_13_0" tl="B4" linkIndex="13" dir="s" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="2" toLane="2" via=":B4_13_1" tl="B4" linkIndex="14" dir="s" state="o"/>
    <connection from="A4B4" to="B4top1" fromLane="2" toLane="2" via=":B4_15_0" tl="B4" linkIndex="15" dir="l" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_4_0" tl="A0" linkIndex="4" dir="r" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_5_0" tl="A0" linkIndex="5" dir="s" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="2" toLane="2" via=":A0_5_1" tl="A0" linkIndex="6" dir="s" state="o"/>
    <connection from="B0A0" to="A0bottom0" fromLane="2" toLane="2" via=":A0_7_0" tl="A0" linkIndex="7" dir="l" state="o"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="2" toLane="2" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="2" toLane="2" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_12_0" tl="C0" linkIndex="12" dir="r" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_13_0" tl="C0" linkIndex="13" dir="s" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="2" toLane="2" via=":C0_13_1" tl="C0" linkIndex="14" dir="s" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="2" toLane="2" via=":C0_15_0" tl="C0" linkIndex="15" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="2" toLane="2" via=":A1_5_1" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="2" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="o"/>
    <connection from="B1B0" to="B0bottom1" fromLane="2" toLane="2" via=":B0_1_1" tl="B0" linkIndex="2" dir="s" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="2" toLane="2" via=":B0_3_0" tl="B0" linkIndex="3" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="2" toLane="2" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="o"/>
    <connection from="B1B2" to="B2A2" fromLane="2" toLane="2" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="2" toLane="2" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_4_0" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="1" via=":A2_5_0" tl="A2" linkIndex="5" dir="s" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="2" toLane="2" via=":A2_5_1" tl="A2" linkIndex="6" dir="s" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="2" toLane="2" via=":A2_7_0" tl="A2" linkIndex="7" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="2" toLane="2" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="2" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_8_0" tl="B3" linkIndex="8" dir="r" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_9_0" tl="B3" linkIndex="9" dir="s" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="2" toLane="2" via=":B3_9_1" tl="B3" linkIndex="10" dir="s" state="o"/>
    <connection from="B2B3" to="B3A3" fromLane="2" toLane="2" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="2" toLane="2" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="2" toLane="2" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="1" toLane="1" via=":A3_4_0" tl="A3" linkIndex="4" dir="r" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="1" toLane="1" via=":A3_5_0" tl="A3" linkIndex="5" dir="s" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="2" toLane="2" via=":A3_5_1" tl="A3" linkIndex="6" dir="s" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="2" toLane="2" via=":A3_7_0" tl="A3" linkIndex="7" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="2" toLane="2" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="2" toLane="2" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="1" via=":B4_8_0" tl="B4" linkIndex="8" dir="r" state="o"/>
    <connection from="B3B4" to="B4top1" fromLane="1" toLane="1" via=":B4_9_0" tl="B4" linkIndex="9" dir="s" state="o"/>
    <connection from="B3B4" to="B4top1" fromLane="2" toLane="2" via=":B4_9_1" tl="B4" linkIndex="10" dir="s" state="o"/>
    <connection from="B3B4" to="B4A4" fromLane="2" toLane="2" via=":B4_11_0" tl="B4" linkIndex="11" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_12_0" tl="C3" linkIndex="12" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_13_0" tl="C3" linkIndex="13" dir="s" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="2" toLane="2" via=":C3_13_1" tl="C3" linkIndex="14" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="2" toLane="2" via=":C3_15_0" tl="C3" linkIndex="15" dir="l" state="o"/>
    <connection from="B4A4" to="A4top0" fromLane="1" toLane="1" via=":A4_4_0" tl="A4" linkIndex="4" dir="r" state="o"/>
    <connection from="B4A4" to="A4left4" fromLane="1" toLane="1" via=":A4_5_0" tl="A4" linkIndex="5" dir="s" state="o"/>
    <connection from="B4A4" to="A4left4" fromLane="2" toLane="2" via=":A4_5_1" tl="A4" linkIndex="6" dir="s" state="o"/>
    <connection from="B4A4" to="A4A3" fromLane="2" toLane="2" via=":A4_7_0" tl="A4" linkIndex="7" dir="l" state="o"/>
    <connection from="B4B3" to="B3A3" fromLane="1" toLane="1" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="2" toLane="2" via=":B3_1_1" tl="B3" linkIndex="2" dir="s" state="o"/>
    <connection from="B4B3" to="B3C3" fromLane="2" toLane="2" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_12_0" tl="C4" linkIndex="12" dir="r" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_13_0" tl="C4" linkIndex="13" dir="s" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="2" toLane="2" via=":C4_13_1" tl="C4" linkIndex="14" dir="s" state="o"/>
    <connection from="B4C4" to="C4top2" fromLane="2" toLane="2" via=":C4_15_0" tl="C4" linkIndex="15" dir="l" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_4_0" tl="B0" linkIndex="4" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_0" tl="B0" linkIndex="5" dir="s" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="2" toLane="2" via=":B0_5_1" tl="B0" linkIndex="6" dir="s" state="o"/>
    <connection from="C0B0" to="B0bottom1" fromLane="2" toLane="2" via=":B0_7_0" tl="B0" linkIndex="7" dir="l" state="o"/>
    <connection from="C0C1" to="C1D1" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="2" toLane="2" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="o"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="2" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_12_0" tl="D0" linkIndex="12" dir="r" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_13_0" tl="D0" linkIndex="13" dir="s" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="2" toLane="2" via=":D0_13_1" tl="D0" linkIndex="14" dir="s" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="2" toLane="2" via=":D0_15_0" tl="D0" linkIndex="15" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="2" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="o"/>
    <connection from="C1C0" to="C0bottom2" fromLane="2" toLane="2" via=":C0_1_1" tl="C0" linkIndex="2" dir="s" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="2" toLane="2" via=":C0_3_0" tl="C0" linkIndex="3" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="2" toLane="2" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="2" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_12_0" tl="D1" linkIndex="12" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_13_0" tl="D1" linkIndex="13" dir="s" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="2" toLane="2" via=":D1_13_1" tl="D1" linkIndex="14" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="2" toLane="2" via=":D1_15_0" tl="D1" linkIndex="15" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="2" toLane="2" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="2" toLane="2" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="2" toLane="2" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="r" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="s" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="2" toLane="2" via=":C3_9_1" tl="C3" linkIndex="10" dir="s" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="2" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_12_0" tl="D2" linkIndex="12" dir="r" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_13_0" tl="D2" linkIndex="13" dir="s" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="2" toLane="2" via=":D2_13_1" tl="D2" linkIndex="14" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="2" toLane="2" via=":D2_15_0" tl="D2" linkIndex="15" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_4_0" tl="B3" linkIndex="4" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_0" tl="B3" linkIndex="5" dir="s" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="2" toLane="2" via=":B3_5_1" tl="B3" linkIndex="6" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="2" toLane="2" via=":B3_7_0" tl="B3" linkIndex="7" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="2" toLane="2" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="2" toLane="2" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="1" toLane="1" via=":C4_8_0" tl="C4" linkIndex="8" dir="r" state="o"/>
    <connection from="C3C4" to="C4top2" fromLane="1" toLane="1" via=":C4_9_0" tl="C4" linkIndex="9" dir="s" state="o"/>
    <connection from="C3C4" to="C4top2" fromLane="2" toLane="2" via=":C4_9_1" tl="C4" linkIndex="10" dir="s" state="o"/>
    <connection from="C3C4" to="C4B4" fromLane="2" toLane="2" via=":C4_11_0" tl="C4" linkIndex="11" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_12_0" tl="D3" linkIndex="12" dir="r" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_13_0" tl="D3" linkIndex="13" dir="s" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="2" toLane="2" via=":D3_13_1" tl="D3" linkIndex="14" dir="s" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="2" toLane="2" via=":D3_15_0" tl="D3" linkIndex="15" dir="l" state="o"/>
    <connection from="C4B4" to="B4top1" fromLane="1" toLane="1" via=":B4_4_0" tl="B4" linkIndex="4" dir="r" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_5_0" tl="B4" linkIndex="5" dir="s" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="2" toLane="2" via=":B4_5_1" tl="B4" linkIndex="6" dir="s" state="o"/>
    <connection from="C4B4" to="B4B3" fromLane="2" toLane="2" via=":B4_7_0" tl="B4" linkIndex="7" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="2" toLane="2" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="o"/>
    <connection from="C4C3" to="C3D3" fromLane="2" toLane="2" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_12_0" tl="D4" linkIndex="12" dir="r" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_13_0" tl="D4" linkIndex="13" dir="s" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="2" toLane="2" via=":D4_13_1" tl="D4" linkIndex="14" dir="s" state="o"/>
    <connection from="C4D4" to="D4top3" fromLane="2" toLane="2" via=":D4_15_0" tl="D4" linkIndex="15" dir="l" state="o"/>
    <connection from="D0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_4_0" tl="C0" linkIndex="4" dir="r" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_5_0" tl="C0" linkIndex="5" dir="s" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="2" toLane="2" via=":C0_5_1" tl="C0" linkIndex="6" dir="s" state="o"/>
    <connection from="D0C0" to="C0bottom2" fromLane="2" toLane="2" via=":C0_7_0" tl="C0" linkIndex="7" dir="l" state="o"/>
    <connection from="D0D1" to="D1E1" fromLane="1" toLane="1" via=":D1_8_0" tl="D1" linkIndex="8" dir="r" state="o"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_0" tl="D1" linkIndex="9" dir="s" state="o"/>
    <connection from="D0D1" to="D1D2" fromLane="2" toLane="2" via=":D1_9_1" tl="D1" linkIndex="10" dir="s" state="o"/>
    <connection from="D0D1" to="D1C1" fromLane="2" toLane="2" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="D0E0" to="E0bottom4" fromLane="1" toLane="1" via=":E0_12_0" tl="E0" linkIndex="12" dir="r" state="o"/>
    <connection from="D0E0" to="E0right0" fromLane="1" toLane="1" via=":E0_13_0" tl="E0" linkIndex="13" dir="s" state="o"/>
    <connection from="D0E0" to="E0right0" fromLane="2" toLane="2" via=":E0_13_1" tl="E0" linkIndex="14" dir="s" state="o"/>
    <connection from="D0E0" to="E0E1" fromLane="2" toLane="2" via=":E0_15_0" tl="E0" linkIndex="15" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="2" toLane="2" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="2" toLane="2" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="o"/>
    <connection from="D1D0" to="D0bottom3" fromLane="2" toLane="2" via=":D0_1_1" tl="D0" linkIndex="2" dir="s" state="o"/>
    <connection from="D1D0" to="D0E0" fromLane="2" toLane="2" via=":D0_3_0" tl="D0" linkIndex="3" dir="l" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="1" toLane="1" via=":D2_8_0" tl="D2" linkIndex="8" dir="r" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_0" tl="D2" linkIndex="9" dir="s" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="2" toLane="2" via=":D2_9_1" tl="D2" linkIndex="10" dir="s" state="o"/>
    <connection from="D1D2" to="D2C2" fromLane="2" toLane="2" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_12_0" tl="E1" linkIndex="12" dir="r" state="o"/>
    <connection from="D1E1" to="E1right1" fromLane="1" toLane="1" via=":E1_13_0" tl="E1" linkIndex="13" dir="s" state="o"/>
    <connection from="D1E1" to="E1right1" fromLane="2" toLane="2" via=":E1_13_1" tl="E1" linkIndex="14" dir="s" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="2" toLane="2" via=":E1_15_0" tl="E1" linkIndex="15" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="2" toLane="2" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="2" toLane="2" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="1" toLane="1" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="o"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="o"/>
    <connection from="D2D1" to="D1D0" fromLane="2" toLane="2" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="o"/>
    <connection from="D2D1" to="D1E1" fromLane="2" toLane="2" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="1" toLane="1" via=":D3_8_0" tl="D3" linkIndex="8" dir="r" state="o"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_9_0" tl="D3" linkIndex="9" dir="s" state="o"/>
    <connection from="D2D3" to="D3D4" fromLane="2" toLane="2" via=":D3_9_1" tl="D3" linkIndex="10" dir="s" state="o"/>
    <connection from="D2D3" to="D3C3" fromLane="2" toLane="2" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_12_0" tl="E2" linkIndex="12" dir="r" state="o"/>
    <connection from="D2E2" to="E2right2" fromLane="1" toLane="1" via=":E2_13_0" tl="E2" linkIndex="13" dir="s" state="o"/>
    <connection from="D2E2" to="E2right2" fromLane="2" toLane="2" via=":E2_13_1" tl="E2" linkIndex="14" dir="s" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="2" toLane="2" via=":E2_15_0" tl="E2" linkIndex="15" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_0" tl="C3" linkIndex="5" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="2" toLane="2" via=":C3_5_1" tl="C3" linkIndex="6" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="2" toLane="2" via=":C3_7_0" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="1" toLane="1" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="2" toLane="2" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="o"/>
    <connection from="D3D2" to="D2E2" fromLane="2" toLane="2" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="1" toLane="1" via=":D4_8_0" tl="D4" linkIndex="8" dir="r" state="o"/>
    <connection from="D3D4" to="D4top3" fromLane="1" toLane="1" via=":D4_9_0" tl="D4" linkIndex="9" dir="s" state="o"/>
    <connection from="D3D4" to="D4top3" fromLane="2" toLane="2" via=":D4_9_1" tl="D4" linkIndex="10" dir="s" state="o"/>
    <connection from="D3D4" to="D4C4" fromLane="2" toLane="2" via=":D4_11_0" tl="D4" linkIndex="11" dir="l" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_12_0" tl="E3" linkIndex="12" dir="r" state="o"/>
    <connection from="D3E3" to="E3right3" fromLane="1" toLane="1" via=":E3_13_0" tl="E3" linkIndex="13" dir="s" state="o"/>
    <connection from="D3E3" to="E3right3" fromLane="2" toLane="2" via=":E3_13_1" tl="E3" linkIndex="14" dir="s" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="2" toLane="2" via=":E3_15_0" tl="E3" linkIndex="15" dir="l" state="o"/>
    <connection from="D4C4" to="C4top2" fromLane="1" toLane="1" via=":C4_4_0" tl="C4" linkIndex="4" dir="r" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_5_0" tl="C4" linkIndex="5" dir="s" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="2" toLane="2" via=":C4_5_1" tl="C4" linkIndex="6" dir="s" state="o"/>
    <connection from="D4C4" to="C4C3" fromLane="2" toLane="2" via=":C4_7_0" tl="C4" linkIndex="7" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="1" toLane="1" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="o"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="o"/>
    <connection from="D4D3" to="D3D2" fromLane="2" toLane="2" via=":D3_1_1" tl="D3" linkIndex="2" dir="s" state="o"/>
    <connection from="D4D3" to="D3E3" fromLane="2" toLane="2" via=":D3_3_0" tl="D3" linkIndex="3" dir="l" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_12_0" tl="E4" linkIndex="12" dir="r" state="o"/>
    <connection from="D4E4" to="E4right4" fromLane="1" toLane="1" via=":E4_13_0" tl="E4" linkIndex="13" dir="s" state="o"/>
    <connection from="D4E4" to="E4right4" fromLane="2" toLane="2" via=":E4_13_1" tl="E4" linkIndex="14" dir="s" state="o"/>
    <connection from="D4E4" to="E4top4" fromLane="2" toLane="2" via=":E4_15_0" tl="E4" linkIndex="15" dir="l" state="o"/>
    <connection from="E0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_4_0" tl="D0" linkIndex="4" dir="r" state="o"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_5_0" tl="D0" linkIndex="5" dir="s" state="o"/>
    <connection from="E0D0" to="D0C0" fromLane="2" toLane="2" via=":D0_5_1" tl="D0" linkIndex="6" dir="s" state="o"/>
    <connection from="E0D0" to="D0bottom3" fromLane="2" toLane="2" via=":D0_7_0" tl="D0" linkIndex="7" dir="l" state="o"/>
    <connection from="E0E1" to="E1right1" fromLane="1" toLane="1" via=":E1_8_0" tl="E1" linkIndex="8" dir="r" state="o"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_9_0" tl="E1" linkIndex="9" dir="s" state="o"/>
    <connection from="E0E1" to="E1E2" fromLane="2" toLane="2" via=":E1_9_1" tl="E1" linkIndex="10" dir="s" state="o"/>
    <connection from="E0E1" to="E1D1" fromLane="2" toLane="2" via=":E1_11_0" tl="E1" linkIndex="11" dir="l" state="o"/>
    <connection from="E1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_4_0" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_5_0" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="2" toLane="2" via=":D1_5_1" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="2" toLane="2" via=":D1_7_0" tl="D1" linkIndex="7" dir="l" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="1" toLane="1" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="o"/>
    <connection from="E1E0" to="E0bottom4" fromLane="1" toLane="1" via=":E0_1_0" tl="E0" linkIndex="1" dir="s" state="o"/>
    <connection from="E1E0" to="E0bottom4" fromLane="2" toLane="2" via=":E0_1_1" tl="E0" linkIndex="2" dir="s" state="o"/>
    <connection from="E1E0" to="E0right0" fromLane="2" toLane="2" via=":E0_3_0" tl="E0" linkIndex="3" dir="l" state="o"/>
    <connection from="E1E2" to="E2right2" fromLane="1" toLane="1" via=":E2_8_0" tl="E2" linkIndex="8" dir="r" state="o"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_9_0" tl="E2" linkIndex="9" dir="s" state="o"/>
    <connection from="E1E2" to="E2E3" fromLane="2" toLane="2" via=":E2_9_1" tl="E2" linkIndex="10" dir="s" state="o"/>
    <connection from="E1E2" to="E2D2" fromLane="2" toLane="2" via=":E2_11_0" tl="E2" linkIndex="11" dir="l" state="o"/>
    <connection from="E2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_4_0" tl="D2" linkIndex="4" dir="r" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_5_0" tl="D2" linkIndex="5" dir="s" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="2" toLane="2" via=":D2_5_1" tl="D2" linkIndex="6" dir="s" state="o"/>
    <connection from="E2D2" to="D2D1" fromLane="2" toLane="2" via=":D2_7_0" tl="D2" linkIndex="7" dir="l" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="1" toLane="1" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="o"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="o"/>
    <connection from="E2E1" to="E1E0" fromLane="2" toLane="2" via=":E1_1_1" tl="E1" linkIndex="2" dir="s" state="o"/>
    <connection from="E2E1" to="E1right1" fromLane="2" toLane="2" via=":E1_3_0" tl="E1" linkIndex="3" dir="l" state="o"/>
    <connection from="E2E3" to="E3right3" fromLane="1" toLane="1" via=":E3_8_0" tl="E3" linkIndex="8" dir="r" state="o"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_9_0" tl="E3" linkIndex="9" dir="s" state="o"/>
    <connection from="E2E3" to="E3E4" fromLane="2" toLane="2" via=":E3_9_1" tl="E3" linkIndex="10" dir="s" state="o"/>
    <connection from="E2E3" to="E3D3" fromLane="2" toLane="2" via=":E3_11_0" tl="E3" linkIndex="11" dir="l" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_4_0" tl="D3" linkIndex="4" dir="r" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_5_0" tl="D3" linkIndex="5" dir="s" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="2" toLane="2" via=":D3_5_1" tl="D3" linkIndex="6" dir="s" state="o"/>
    <connection from="E3D3" to="D3D2" fromLane="2" toLane="2" via=":D3_7_0" tl="D3" linkIndex="7" dir="l" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="1" toLane="1" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="o"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="o"/>
    <connection from="E3E2" to="E2E1" fromLane="2" toLane="2" via=":E2_1_1" tl="E2" linkIndex="2" dir="s" state="o"/>
    <connection from="E3E2" to="E2right2" fromLane="2" toLane="2" via=":E2_3_0" tl="E2" linkIndex="3" dir="l" state="o"/>
    <connection from="E3E4" to="E4right4" fromLane="1" toLane="1" via=":E4_8_0" tl="E4" linkIndex="8" dir="r" state="o"/>
    <connection from="E3E4" to="E4top4" fromLane="1" toLane="1" via=":E4_9_0" tl="E4" linkIndex="9" dir="s" state="o"/>
    <connection from="E3E4" to="E4top4" fromLane="2" toLane="2" via=":E4_9_1" tl="E4" linkIndex="10" dir="s" state="o"/>
    <connection from="E3E4" to="E4D4" fromLane="2" toLane="2" via=":E4_11_0" tl="E4" linkIndex="11" dir="l" state="o"/>
    <connection from="E4D4" to="D4top3" fromLane="1" toLane="1" via=":D4_4_0" tl="D4" linkIndex="4" dir="r" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_5_0" tl="D4" linkIndex="5" dir="s" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="2" toLane="2" via=":D4_5_1" tl="D4" linkIndex="6" dir="s" state="o"/>
    <connection from="E4D4" to="D4D3" fromLane="2" toLane="2" via=":D4_7_0" tl="D4" linkIndex="7" dir="l" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="1" toLane="1" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="o"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="o"/>
    <connection from="E4E3" to="E3E2" fromLane="2" toLane="2" via=":E3_1_1" tl="E3" linkIndex="2" dir="s" state="o"/>
    <connection from="E4E3" to="E3right3" fromLane="2" toLane="2" via=":E3_3_0" tl="E3" linkIndex="3" dir="l" state="o"/>
    <connection from="bottom0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_8_0" tl="A0" linkIndex="8" dir="r" state="o"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_9_0" tl="A0" linkIndex="9" dir="s" state="o"/>
    <connection from="bottom0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_9_1" tl="A0" linkIndex="10" dir="s" state="o"/>
    <connection from="bottom0A0" to="A0left0" fromLane="2" toLane="2" via=":A0_11_0" tl="A0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_8_0" tl="B0" linkIndex="8" dir="r" state="o"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_9_0" tl="B0" linkIndex="9" dir="s" state="o"/>
    <connection from="bottom1B0" to="B0B1" fromLane="2" toLane="2" via=":B0_9_1" tl="B0" linkIndex="10" dir="s" state="o"/>
    <connection from="bottom1B0" to="B0A0" fromLane="2" toLane="2" via=":B0_11_0" tl="B0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom2C0" to="C0D0" fromLane="1" toLane="1" via=":C0_8_0" tl="C0" linkIndex="8" dir="r" state="o"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="1" via=":C0_9_0" tl="C0" linkIndex="9" dir="s" state="o"/>
    <connection from="bottom2C0" to="C0C1" fromLane="2" toLane="2" via=":C0_9_1" tl="C0" linkIndex="10" dir="s" state="o"/>
    <connection from="bottom2C0" to="C0B0" fromLane="2" toLane="2" via=":C0_11_0" tl="C0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom3D0" to="D0E0" fromLane="1" toLane="1" via=":D0_8_0" tl="D0" linkIndex="8" dir="r" state="o"/>
    <connection from="bottom3D0" to="D0D1" fromLane="1" toLane="1" via=":D0_9_0" tl="D0" linkIndex="9" dir="s" state="o"/>
    <connection from="bottom3D0" to="D0D1" fromLane="2" toLane="2" via=":D0_9_1" tl="D0" linkIndex="10" dir="s" state="o"/>
    <connection from="bottom3D0" to="D0C0" fromLane="2" toLane="2" via=":D0_11_0" tl="D0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom4E0" to="E0right0" fromLane="1" toLane="1" via=":E0_8_0" tl="E0" linkIndex="8" dir="r" state="o"/>
    <connection from="bottom4E0" to="E0E1" fromLane="1" toLane="1" via=":E0_9_0" tl="E0" linkIndex="9" dir="s" state="o"/>
    <connection from="bottom4E0" to="E0E1" fromLane="2" toLane="2" via=":E0_9_1" tl="E0" linkIndex="10" dir="s" state="o"/>
    <connection from="bottom4E0" to="E0D0" fromLane="2" toLane="2" via=":E0_11_0" tl="E0" linkIndex="11" dir="l" state="o"/>
    <connection from="left0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_12_0" tl="A0" linkIndex="12" dir="r" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_13_0" tl="A0" linkIndex="13" dir="s" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="2" toLane="2" via=":A0_13_1" tl="A0" linkIndex="14" dir="s" state="o"/>
    <connection from="left0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_15_0" tl="A0" linkIndex="15" dir="l" state="o"/>
    <connection from="left1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="2" toLane="2" via=":A1_13_1" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="left1A1" to="A1A2" fromLane="2" toLane="2" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="left2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_12_0" tl="A2" linkIndex="12" dir="r" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_13_0" tl="A2" linkIndex="13" dir="s" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="2" toLane="2" via=":A2_13_1" tl="A2" linkIndex="14" dir="s" state="o"/>
    <connection from="left2A2" to="A2A3" fromLane="2" toLane="2" via=":A2_15_0" tl="A2" linkIndex="15" dir="l" state="o"/>
    <connection from="left3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_12_0" tl="A3" linkIndex="12" dir="r" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="1" toLane="1" via=":A3_13_0" tl="A3" linkIndex="13" dir="s" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="2" toLane="2" via=":A3_13_1" tl="A3" linkIndex="14" dir="s" state="o"/>
    <connection from="left3A3" to="A3A4" fromLane="2" toLane="2" via=":A3_15_0" tl="A3" linkIndex="15" dir="l" state="o"/>
    <connection from="left4A4" to="A4A3" fromLane="1" toLane="1" via=":A4_12_0" tl="A4" linkIndex="12" dir="r" state="o"/>
    <connection from="left4A4" to="A4B4" fromLane="1" toLane="1" via=":A4_13_0" tl="A4" linkIndex="13" dir="s" state="o"/>
    <connection from="left4A4" to="A4B4" fromLane="2" toLane="2" via=":A4_13_1" tl="A4" linkIndex="14" dir="s" state="o"/>
    <connection from="left4A4" to="A4top0" fromLane="2" toLane="2" via=":A4_15_0" tl="A4" linkIndex="15" dir="l" state="o"/>
    <connection from="right0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_4_0" tl="E0" linkIndex="4" dir="r" state="o"/>
    <connection from="right0E0" to="E0D0" fromLane="1" toLane="1" via=":E0_5_0" tl="E0" linkIndex="5" dir="s" state="o"/>
    <connection from="right0E0" to="E0D0" fromLane="2" toLane="2" via=":E0_5_1" tl="E0" linkIndex="6" dir="s" state="o"/>
    <connection from="right0E0" to="E0bottom4" fromLane="2" toLane="2" via=":E0_7_0" tl="E0" linkIndex="7" dir="l" state="o"/>
    <connection from="right1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_4_0" tl="E1" linkIndex="4" dir="r" state="o"/>
    <connection from="right1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_5_0" tl="E1" linkIndex="5" dir="s" state="o"/>
    <connection from="right1E1" to="E1D1" fromLane="2" toLane="2" via=":E1_5_1" tl="E1" linkIndex="6" dir="s" state="o"/>
    <connection from="right1E1" to="E1E0" fromLane="2" toLane="2" via=":E1_7_0" tl="E1" linkIndex="7" dir="l" state="o"/>
    <connection from="right2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_4_0" tl="E2" linkIndex="4" dir="r" state="o"/>
    <connection from="right2E2" to="E2D2" fromLane="1" toLane="1" via=":E2_5_0" tl="E2" linkIndex="5" dir="s" state="o"/>
    <connection from="right2E2" to="E2D2" fromLane="2" toLane="2" via=":E2_5_1" tl="E2" linkIndex="6" dir="s" state="o"/>
    <connection from="right2E2" to="E2E1" fromLane="2" toLane="2" via=":E2_7_0" tl="E2" linkIndex="7" dir="l" state="o"/>
    <connection from="right3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_4_0" tl="E3" linkIndex="4" dir="r" state="o"/>
    <connection from="right3E3" to="E3D3" fromLane="1" toLane="1" via=":E3_5_0" tl="E3" linkIndex="5" dir="s" state="o"/>
    <connection from="right3E3" to="E3D3" fromLane="2" toLane="2" via=":E3_5_1" tl="E3" linkIndex="6" dir="s" state="o"/>
    <connection from="right3E3" to="E3E2" fromLane="2" toLane="2" via=":E3_7_0" tl="E3" linkIndex="7" dir="l" state="o"/>
    <connection from="right4E4" to="E4top4" fromLane="1" toLane="1" via=":E4_4_0" tl="E4" linkIndex="4" dir="r" state="o"/>
    <connection from="right4E4" to="E4D4" fromLane="1" toLane="1" via=":E4_5_0" tl="E4" linkIndex="5" dir="s" state="o"/>
    <connection from="right4E4" to="E4D4" fromLane="2" toLane="2" via=":E4_5_1" tl="E4" linkIndex="6" dir="s" state="o"/>
    <connection from="right4E4" to="E4E3" fromLane="2" toLane="2" via=":E4_7_0" tl="E4" linkIndex="7" dir="l" state="o"/>
    <connection from="top0A4" to="A4left4" fromLane="1" toLane="1" via=":A4_0_0" tl="A4" linkIndex="0" dir="r" state="o"/>
    <connection from="top0A4" to="A4A3" fromLane="1" toLane="1" via=":A4_1_0" tl="A4" linkIndex="1" dir="s" state="o"/>
    <connection from="top0A4" to="A4A3" fromLane="2" toLane="2" via=":A4_1_1" tl="A4" linkIndex="2" dir="s" state="o"/>
    <connection from="top0A4" to="A4B4" fromLane="2" toLane="2" via=":A4_3_0" tl="A4" linkIndex="3" dir="l" state="o"/>
    <connection from="top1B4" to="B4A4" fromLane="1" toLane="1" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="o"/>
    <connection from="top1B4" to="B4B3" fromLane="1" toLane="1" via=":B4_1_0" tl="B4" linkIndex="1" dir="s" state="o"/>
    <connection from="top1B4" to="B4B3" fromLane="2" toLane="2" via=":B4_1_1" tl="B4" linkIndex="2" dir="s" state="o"/>
    <connection from="top1B4" to="B4C4" fromLane="2" toLane="2" via=":B4_3_0" tl="B4" linkIndex="3" dir="l" state="o"/>
    <connection from="top2C4" to="C4B4" fromLane="1" toLane="1" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="o"/>
    <connection from="top2C4" to="C4C3" fromLane="1" toLane="1" via=":C4_1_0" tl="C4" linkIndex="1" dir="s" state="o"/>
    <connection from="top2C4" to="C4C3" fromLane="2" toLane="2" via=":C4_1_1" tl="C4" linkIndex="2" dir="s" state="o"/>
    <connection from="top2C4" to="C4D4" fromLane="2" toLane="2" via=":C4_3_0" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="top3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="o"/>
    <connection from="top3D4" to="D4D3" fromLane="1" toLane="1" via=":D4_1_0" tl="D4" linkIndex="1" dir="s" state="o"/>
    <connection from="top3D4" to="D4D3" fromLane="2" toLane="2" via=":D4_1_1" tl="D4" linkIndex="2" dir="s" state="o"/>
    <connection from="top3D4" to="D4E4" fromLane="2" toLane="2" via=":D4_3_0" tl="D4" linkIndex="3" dir="l" state="o"/>
    <connection from="top4E4" to="E4D4" fromLane="1" toLane="1" via=":E4_0_0" tl="E4" linkIndex="0" dir="r" state="o"/>
    <connection from="top4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_1_0" tl="E4" linkIndex="1" dir="s" state="o"/>
    <connection from="top4E4" to="E4E3" fromLane="2" toLane="2" via=":E4_1_1" tl="E4" linkIndex="2" dir="s" state="o"/>
    <connection from="top4E4" to="E4right4" fromLane="2" toLane="2" via=":E4_3_0" tl="E4" linkIndex="3" dir="l" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="1" via=":A0_16_0" dir="r" state="m"/>
    <connection from=":A0_16" to="A0left0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_3" to="A0B0" fromLane="0" toLane="2" via=":A0_17_0" dir="l" state="m"/>
    <connection from=":A0_17" to="A0B0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="1" via=":A0_18_0" dir="r" state="m"/>
    <connection from=":A0_18" to="A0A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_5" to="A0left0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_7" to="A0bottom0" fromLane="0" toLane="2" via=":A0_19_0" dir="l" state="m"/>
    <connection from=":A0_19" to="A0bottom0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A0_8" to="A0B0" fromLane="0" toLane="1" via=":A0_20_0" dir="r" state="m"/>
    <connection from=":A0_20" to="A0B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_9" to="A0A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_11" to="A0left0" fromLane="0" toLane="2" via=":A0_21_0" dir="l" state="m"/>
    <connection from=":A0_21" to="A0left0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A0_12" to="A0bottom0" fromLane="0" toLane="1" via=":A0_22_0" dir="r" state="m"/>
    <connection from=":A0_22" to="A0bottom0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A0_13" to="A0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A0_15" to="A0A1" fromLane="0" toLane="2" via=":A0_23_0" dir="l" state="m"/>
    <connection from=":A0_23" to="A0A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="1" via=":A1_16_0" dir="r" state="m"/>
    <connection from=":A1_16" to="A1left1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="2" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="1" via=":A1_18_0" dir="r" state="m"/>
    <connection from=":A1_18" to="A1A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_5" to="A1left1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="0" toLane="2" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1A0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="1" via=":A1_20_0" dir="r" state="m"/>
    <connection from=":A1_20" to="A1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_11" to="A1left1" fromLane="0" toLane="2" via=":A1_21_0" dir="l" state="m"/>
    <connection from=":A1_21" to="A1left1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="1" via=":A1_22_0" dir="r" state="m"/>
    <connection from=":A1_22" to="A1A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A1_15" to="A1A2" fromLane="0" toLane="2" via=":A1_23_0" dir="l" state="m"/>
    <connection from=":A1_23" to="A1A2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="1" via=":A2_16_0" dir="r" state="m"/>
    <connection from=":A2_16" to="A2left2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="2" via=":A2_17_0" dir="l" state="m"/>
    <connection from=":A2_17" to="A2B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="1" via=":A2_18_0" dir="r" state="m"/>
    <connection from=":A2_18" to="A2A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_5" to="A2left2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A1" fromLane="0" toLane="2" via=":A2_19_0" dir="l" state="m"/>
    <connection from=":A2_19" to="A2A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="1" via=":A2_20_0" dir="r" state="m"/>
    <connection from=":A2_20" to="A2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_9" to="A2A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_11" to="A2left2" fromLane="0" toLane="2" via=":A2_21_0" dir="l" state="m"/>
    <connection from=":A2_21" to="A2left2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_12" to="A2A1" fromLane="0" toLane="1" via=":A2_22_0" dir="r" state="m"/>
    <connection from=":A2_22" to="A2A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_13" to="A2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A2_15" to="A2A3" fromLane="0" toLane="2" via=":A2_23_0" dir="l" state="m"/>
    <connection from=":A2_23" to="A2A3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="1" via=":A3_16_0" dir="r" state="m"/>
    <connection from=":A3_16" to="A3left3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_1" to="A3A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_3" to="A3B3" fromLane="0" toLane="2" via=":A3_17_0" dir="l" state="m"/>
    <connection from=":A3_17" to="A3B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A3_4" to="A3A4" fromLane="0" toLane="1" via=":A3_18_0" dir="r" state="m"/>
    <connection from=":A3_18" to="A3A4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_5" to="A3left3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_5" to="A3left3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_7" to="A3A2" fromLane="0" toLane="2" via=":A3_19_0" dir="l" state="m"/>
    <connection from=":A3_19" to="A3A2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A3_8" to="A3B3" fromLane="0" toLane="1" via=":A3_20_0" dir="r" state="m"/>
    <connection from=":A3_20" to="A3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_9" to="A3A4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_9" to="A3A4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_11" to="A3left3" fromLane="0" toLane="2" via=":A3_21_0" dir="l" state="m"/>
    <connection from=":A3_21" to="A3left3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A3_12" to="A3A2" fromLane="0" toLane="1" via=":A3_22_0" dir="r" state="m"/>
    <connection from=":A3_22" to="A3A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_13" to="A3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_13" to="A3B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A3_15" to="A3A4" fromLane="0" toLane="2" via=":A3_23_0" dir="l" state="m"/>
    <connection from=":A3_23" to="A3A4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A4_0" to="A4left4" fromLane="0" toLane="1" via=":A4_16_0" dir="r" state="m"/>
    <connection from=":A4_16" to="A4left4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A4_1" to="A4A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A4_1" to="A4A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A4_3" to="A4B4" fromLane="0" toLane="2" via=":A4_17_0" dir="l" state="m"/>
    <connection from=":A4_17" to="A4B4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A4_4" to="A4top0" fromLane="0" toLane="1" via=":A4_18_0" dir="r" state="m"/>
    <connection from=":A4_18" to="A4top0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A4_5" to="A4left4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A4_5" to="A4left4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A4_7" to="A4A3" fromLane="0" toLane="2" via=":A4_19_0" dir="l" state="m"/>
    <connection from=":A4_19" to="A4A3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A4_8" to="A4B4" fromLane="0" toLane="1" via=":A4_20_0" dir="r" state="m"/>
    <connection from=":A4_20" to="A4B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A4_9" to="A4top0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A4_9" to="A4top0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A4_11" to="A4left4" fromLane="0" toLane="2" via=":A4_21_0" dir="l" state="m"/>
    <connection from=":A4_21" to="A4left4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A4_12" to="A4A3" fromLane="0" toLane="1" via=":A4_22_0" dir="r" state="m"/>
    <connection from=":A4_22" to="A4A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A4_13" to="A4B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A4_13" to="A4B4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":A4_15" to="A4top0" fromLane="0" toLane="2" via=":A4_23_0" dir="l" state="m"/>
    <connection from=":A4_23" to="A4top0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" via=":B0_16_0" dir="r" state="m"/>
    <connection from=":B0_16" to="B0A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="2" via=":B0_17_0" dir="l" state="m"/>
    <connection from=":B0_17" to="B0C0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="1" via=":B0_18_0" dir="r" state="m"/>
    <connection from=":B0_18" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_7" to="B0bottom1" fromLane="0" toLane="2" via=":B0_19_0" dir="l" state="m"/>
    <connection from=":B0_19" to="B0bottom1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="1" via=":B0_20_0" dir="r" state="m"/>
    <connection from=":B0_20" to="B0C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_11" to="B0A0" fromLane="0" toLane="2" via=":B0_21_0" dir="l" state="m"/>
    <connection from=":B0_21" to="B0A0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_12" to="B0bottom1" fromLane="0" toLane="1" via=":B0_22_0" dir="r" state="m"/>
    <connection from=":B0_22" to="B0bottom1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_13" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="2" via=":B0_23_0" dir="l" state="m"/>
    <connection from=":B0_23" to="B0B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" via=":B1_16_0" dir="r" state="m"/>
    <connection from=":B1_16" to="B1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="2" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" via=":B1_18_0" dir="r" state="m"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="2" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="1" via=":B1_20_0" dir="r" state="m"/>
    <connection from=":B1_20" to="B1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="2" via=":B1_21_0" dir="l" state="m"/>
    <connection from=":B1_21" to="B1A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="1" via=":B1_22_0" dir="r" state="m"/>
    <connection from=":B1_22" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="2" via=":B1_23_0" dir="l" state="m"/>
    <connection from=":B1_23" to="B1B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" via=":B2_16_0" dir="r" state="m"/>
    <connection from=":B2_16" to="B2A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="2" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" via=":B2_18_0" dir="r" state="m"/>
    <connection from=":B2_18" to="B2B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="2" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="1" via=":B2_20_0" dir="r" state="m"/>
    <connection from=":B2_20" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="2" via=":B2_21_0" dir="l" state="m"/>
    <connection from=":B2_21" to="B2A2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="1" via=":B2_22_0" dir="r" state="m"/>
    <connection from=":B2_22" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="2" via=":B2_23_0" dir="l" state="m"/>
    <connection from=":B2_23" to="B2B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="1" via=":B3_16_0" dir="r" state="m"/>
    <connection from=":B3_16" to="B3A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="2" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="1" via=":B3_18_0" dir="r" state="m"/>
    <connection from=":B3_18" to="B3B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="2" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="1" via=":B3_20_0" dir="r" state="m"/>
    <connection from=":B3_20" to="B3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="2" via=":B3_21_0" dir="l" state="m"/>
    <connection from=":B3_21" to="B3A3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="1" via=":B3_22_0" dir="r" state="m"/>
    <connection from=":B3_22" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B3_15" to="B3B4" fromLane="0" toLane="2" via=":B3_23_0" dir="l" state="m"/>
    <connection from=":B3_23" to="B3B4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="1" via=":B4_16_0" dir="r" state="m"/>
    <connection from=":B4_16" to="B4A4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="2" via=":B4_17_0" dir="l" state="m"/>
    <connection from=":B4_17" to="B4C4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B4_4" to="B4top1" fromLane="0" toLane="1" via=":B4_18_0" dir="r" state="m"/>
    <connection from=":B4_18" to="B4top1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_5" to="B4A4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B4_7" to="B4B3" fromLane="0" toLane="2" via=":B4_19_0" dir="l" state="m"/>
    <connection from=":B4_19" to="B4B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="1" via=":B4_20_0" dir="r" state="m"/>
    <connection from=":B4_20" to="B4C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_9" to="B4top1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_9" to="B4top1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B4_11" to="B4A4" fromLane="0" toLane="2" via=":B4_21_0" dir="l" state="m"/>
    <connection from=":B4_21" to="B4A4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B4_12" to="B4B3" fromLane="0" toLane="1" via=":B4_22_0" dir="r" state="m"/>
    <connection from=":B4_22" to="B4B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_13" to="B4C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":B4_15" to="B4top1" fromLane="0" toLane="2" via=":B4_23_0" dir="l" state="m"/>
    <connection from=":B4_23" to="B4top1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" via=":C0_16_0" dir="r" state="m"/>
    <connection from=":C0_16" to="C0B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_3" to="C0D0" fromLane="0" toLane="2" via=":C0_17_0" dir="l" state="m"/>
    <connection from=":C0_17" to="C0D0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="1" via=":C0_18_0" dir="r" state="m"/>
    <connection from=":C0_18" to="C0C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_7" to="C0bottom2" fromLane="0" toLane="2" via=":C0_19_0" dir="l" state="m"/>
    <connection from=":C0_19" to="C0bottom2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_8" to="C0D0" fromLane="0" toLane="1" via=":C0_20_0" dir="r" state="m"/>
    <connection from=":C0_20" to="C0D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_11" to="C0B0" fromLane="0" toLane="2" via=":C0_21_0" dir="l" state="m"/>
    <connection from=":C0_21" to="C0B0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C0_12" to="C0bottom2" fromLane="0" toLane="1" via=":C0_22_0" dir="r" state="m"/>
    <connection from=":C0_22" to="C0bottom2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_13" to="C0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C0_15" to="C0C1" fromLane="0" toLane="2" via=":C0_23_0" dir="l" state="m"/>
    <connection from=":C0_23" to="C0C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" via=":C1_16_0" dir="r" state="m"/>
    <connection from=":C1_16" to="C1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="2" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="1" via=":C1_18_0" dir="r" state="m"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="2" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="1" via=":C1_20_0" dir="r" state="m"/>
    <connection from=":C1_20" to="C1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="2" via=":C1_21_0" dir="l" state="m"/>
    <connection from=":C1_21" to="C1B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="1" via=":C1_22_0" dir="r" state="m"/>
    <connection from=":C1_22" to="C1C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="2" via=":C1_23_0" dir="l" state="m"/>
    <connection from=":C1_23" to="C1C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" via=":C2_16_0" dir="r" state="m"/>
    <connection from=":C2_16" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="2" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="1" via=":C2_18_0" dir="r" state="m"/>
    <connection from=":C2_18" to="C2C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="2" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="1" via=":C2_20_0" dir="r" state="m"/>
    <connection from=":C2_20" to="C2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="2" via=":C2_21_0" dir="l" state="m"/>
    <connection from=":C2_21" to="C2B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="1" via=":C2_22_0" dir="r" state="m"/>
    <connection from=":C2_22" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="2" via=":C2_23_0" dir="l" state="m"/>
    <connection from=":C2_23" to="C2C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="1" via=":C3_16_0" dir="r" state="m"/>
    <connection from=":C3_16" to="C3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="2" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="1" via=":C3_18_0" dir="r" state="m"/>
    <connection from=":C3_18" to="C3C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="2" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="1" via=":C3_20_0" dir="r" state="m"/>
    <connection from=":C3_20" to="C3D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_9" to="C3C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="2" via=":C3_21_0" dir="l" state="m"/>
    <connection from=":C3_21" to="C3B3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C3_12" to="C3C2" fromLane="0" toLane="1" via=":C3_22_0" dir="r" state="m"/>
    <connection from=":C3_22" to="C3C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C3_15" to="C3C4" fromLane="0" toLane="2" via=":C3_23_0" dir="l" state="m"/>
    <connection from=":C3_23" to="C3C4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="1" via=":C4_16_0" dir="r" state="m"/>
    <connection from=":C4_16" to="C4B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="0" toLane="2" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4D4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C4_4" to="C4top2" fromLane="0" toLane="1" via=":C4_18_0" dir="r" state="m"/>
    <connection from=":C4_18" to="C4top2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_5" to="C4B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C4_7" to="C4C3" fromLane="0" toLane="2" via=":C4_19_0" dir="l" state="m"/>
    <connection from=":C4_19" to="C4C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C4_8" to="C4D4" fromLane="0" toLane="1" via=":C4_20_0" dir="r" state="m"/>
    <connection from=":C4_20" to="C4D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_9" to="C4top2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_9" to="C4top2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C4_11" to="C4B4" fromLane="0" toLane="2" via=":C4_21_0" dir="l" state="m"/>
    <connection from=":C4_21" to="C4B4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C4_12" to="C4C3" fromLane="0" toLane="1" via=":C4_22_0" dir="r" state="m"/>
    <connection from=":C4_22" to="C4C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_13" to="C4D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_13" to="C4D4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C4_15" to="C4top2" fromLane="0" toLane="2" via=":C4_23_0" dir="l" state="m"/>
    <connection from=":C4_23" to="C4top2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="1" via=":D0_16_0" dir="r" state="m"/>
    <connection from=":D0_16" to="D0C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_3" to="D0E0" fromLane="0" toLane="2" via=":D0_17_0" dir="l" state="m"/>
    <connection from=":D0_17" to="D0E0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="1" via=":D0_18_0" dir="r" state="m"/>
    <connection from=":D0_18" to="D0D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_5" to="D0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_7" to="D0bottom3" fromLane="0" toLane="2" via=":D0_19_0" dir="l" state="m"/>
    <connection from=":D0_19" to="D0bottom3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D0_8" to="D0E0" fromLane="0" toLane="1" via=":D0_20_0" dir="r" state="m"/>
    <connection from=":D0_20" to="D0E0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_11" to="D0C0" fromLane="0" toLane="2" via=":D0_21_0" dir="l" state="m"/>
    <connection from=":D0_21" to="D0C0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D0_12" to="D0bottom3" fromLane="0" toLane="1" via=":D0_22_0" dir="r" state="m"/>
    <connection from=":D0_22" to="D0bottom3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_13" to="D0E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_13" to="D0E0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D0_15" to="D0D1" fromLane="0" toLane="2" via=":D0_23_0" dir="l" state="m"/>
    <connection from=":D0_23" to="D0D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="1" via=":D1_16_0" dir="r" state="m"/>
    <connection from=":D1_16" to="D1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="2" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1E1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="1" via=":D1_18_0" dir="r" state="m"/>
    <connection from=":D1_18" to="D1D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="2" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_8" to="D1E1" fromLane="0" toLane="1" via=":D1_20_0" dir="r" state="m"/>
    <connection from=":D1_20" to="D1E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="2" via=":D1_21_0" dir="l" state="m"/>
    <connection from=":D1_21" to="D1C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="1" via=":D1_22_0" dir="r" state="m"/>
    <connection from=":D1_22" to="D1D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_13" to="D1E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="2" via=":D1_23_0" dir="l" state="m"/>
    <connection from=":D1_23" to="D1D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="1" via=":D2_16_0" dir="r" state="m"/>
    <connection from=":D2_16" to="D2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="2" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2E2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="1" via=":D2_18_0" dir="r" state="m"/>
    <connection from=":D2_18" to="D2D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="2" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_8" to="D2E2" fromLane="0" toLane="1" via=":D2_20_0" dir="r" state="m"/>
    <connection from=":D2_20" to="D2E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="2" via=":D2_21_0" dir="l" state="m"/>
    <connection from=":D2_21" to="D2C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="1" via=":D2_22_0" dir="r" state="m"/>
    <connection from=":D2_22" to="D2D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_13" to="D2E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="2" via=":D2_23_0" dir="l" state="m"/>
    <connection from=":D2_23" to="D2D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="1" via=":D3_16_0" dir="r" state="m"/>
    <connection from=":D3_16" to="D3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="2" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3E3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="1" via=":D3_18_0" dir="r" state="m"/>
    <connection from=":D3_18" to="D3D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="2" via=":D3_19_0" dir="l" state="m"/>
    <connection from=":D3_19" to="D3D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_8" to="D3E3" fromLane="0" toLane="1" via=":D3_20_0" dir="r" state="m"/>
    <connection from=":D3_20" to="D3E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_9" to="D3D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_11" to="D3C3" fromLane="0" toLane="2" via=":D3_21_0" dir="l" state="m"/>
    <connection from=":D3_21" to="D3C3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D3_12" to="D3D2" fromLane="0" toLane="1" via=":D3_22_0" dir="r" state="m"/>
    <connection from=":D3_22" to="D3D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_13" to="D3E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D3_15" to="D3D4" fromLane="0" toLane="2" via=":D3_23_0" dir="l" state="m"/>
    <connection from=":D3_23" to="D3D4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="1" via=":D4_16_0" dir="r" state="m"/>
    <connection from=":D4_16" to="D4C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="2" via=":D4_17_0" dir="l" state="m"/>
    <connection from=":D4_17" to="D4E4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D4_4" to="D4top3" fromLane="0" toLane="1" via=":D4_18_0" dir="r" state="m"/>
    <connection from=":D4_18" to="D4top3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_5" to="D4C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D4_7" to="D4D3" fromLane="0" toLane="2" via=":D4_19_0" dir="l" state="m"/>
    <connection from=":D4_19" to="D4D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D4_8" to="D4E4" fromLane="0" toLane="1" via=":D4_20_0" dir="r" state="m"/>
    <connection from=":D4_20" to="D4E4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_9" to="D4top3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_9" to="D4top3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D4_11" to="D4C4" fromLane="0" toLane="2" via=":D4_21_0" dir="l" state="m"/>
    <connection from=":D4_21" to="D4C4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":D4_12" to="D4D3" fromLane="0" toLane="1" via=":D4_22_0" dir="r" state="m"/>
    <connection from=":D4_22" to="D4D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_13" to="D4E4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":D4_15" to="D4top3" fromLane="0" toLane="2" via=":D4_23_0" dir="l" state="m"/>
    <connection from=":D4_23" to="D4top3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="1" via=":E0_16_0" dir="r" state="m"/>
    <connection from=":E0_16" to="E0D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E0_3" to="E0right0" fromLane="0" toLane="2" via=":E0_17_0" dir="l" state="m"/>
    <connection from=":E0_17" to="E0right0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E0_4" to="E0E1" fromLane="0" toLane="1" via=":E0_18_0" dir="r" state="m"/>
    <connection from=":E0_18" to="E0E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E0_5" to="E0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_5" to="E0D0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E0_7" to="E0bottom4" fromLane="0" toLane="2" via=":E0_19_0" dir="l" state="m"/>
    <connection from=":E0_19" to="E0bottom4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E0_8" to="E0right0" fromLane="0" toLane="1" via=":E0_20_0" dir="r" state="m"/>
    <connection from=":E0_20" to="E0right0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E0_9" to="E0E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_9" to="E0E1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E0_11" to="E0D0" fromLane="0" toLane="2" via=":E0_21_0" dir="l" state="m"/>
    <connection from=":E0_21" to="E0D0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E0_12" to="E0bottom4" fromLane="0" toLane="1" via=":E0_22_0" dir="r" state="m"/>
    <connection from=":E0_22" to="E0bottom4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E0_13" to="E0right0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_13" to="E0right0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E0_15" to="E0E1" fromLane="0" toLane="2" via=":E0_23_0" dir="l" state="m"/>
    <connection from=":E0_23" to="E0E1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="1" via=":E1_16_0" dir="r" state="m"/>
    <connection from=":E1_16" to="E1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E1_3" to="E1right1" fromLane="0" toLane="2" via=":E1_17_0" dir="l" state="m"/>
    <connection from=":E1_17" to="E1right1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="1" via=":E1_18_0" dir="r" state="m"/>
    <connection from=":E1_18" to="E1E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E1_7" to="E1E0" fromLane="0" toLane="2" via=":E1_19_0" dir="l" state="m"/>
    <connection from=":E1_19" to="E1E0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E1_8" to="E1right1" fromLane="0" toLane="1" via=":E1_20_0" dir="r" state="m"/>
    <connection from=":E1_20" to="E1right1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_9" to="E1E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E1_11" to="E1D1" fromLane="0" toLane="2" via=":E1_21_0" dir="l" state="m"/>
    <connection from=":E1_21" to="E1D1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E1_12" to="E1E0" fromLane="0" toLane="1" via=":E1_22_0" dir="r" state="m"/>
    <connection from=":E1_22" to="E1E0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_13" to="E1right1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_13" to="E1right1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E1_15" to="E1E2" fromLane="0" toLane="2" via=":E1_23_0" dir="l" state="m"/>
    <connection from=":E1_23" to="E1E2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="1" via=":E2_16_0" dir="r" state="m"/>
    <connection from=":E2_16" to="E2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E2_3" to="E2right2" fromLane="0" toLane="2" via=":E2_17_0" dir="l" state="m"/>
    <connection from=":E2_17" to="E2right2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="1" via=":E2_18_0" dir="r" state="m"/>
    <connection from=":E2_18" to="E2E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_5" to="E2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E2_7" to="E2E1" fromLane="0" toLane="2" via=":E2_19_0" dir="l" state="m"/>
    <connection from=":E2_19" to="E2E1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E2_8" to="E2right2" fromLane="0" toLane="1" via=":E2_20_0" dir="r" state="m"/>
    <connection from=":E2_20" to="E2right2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_9" to="E2E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_9" to="E2E3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E2_11" to="E2D2" fromLane="0" toLane="2" via=":E2_21_0" dir="l" state="m"/>
    <connection from=":E2_21" to="E2D2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E2_12" to="E2E1" fromLane="0" toLane="1" via=":E2_22_0" dir="r" state="m"/>
    <connection from=":E2_22" to="E2E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_13" to="E2right2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_13" to="E2right2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E2_15" to="E2E3" fromLane="0" toLane="2" via=":E2_23_0" dir="l" state="m"/>
    <connection from=":E2_23" to="E2E3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="1" via=":E3_16_0" dir="r" state="m"/>
    <connection from=":E3_16" to="E3D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E3_3" to="E3right3" fromLane="0" toLane="2" via=":E3_17_0" dir="l" state="m"/>
    <connection from=":E3_17" to="E3right3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="1" via=":E3_18_0" dir="r" state="m"/>
    <connection from=":E3_18" to="E3E4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_5" to="E3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E3_7" to="E3E2" fromLane="0" toLane="2" via=":E3_19_0" dir="l" state="m"/>
    <connection from=":E3_19" to="E3E2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E3_8" to="E3right3" fromLane="0" toLane="1" via=":E3_20_0" dir="r" state="m"/>
    <connection from=":E3_20" to="E3right3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_9" to="E3E4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_9" to="E3E4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E3_11" to="E3D3" fromLane="0" toLane="2" via=":E3_21_0" dir="l" state="m"/>
    <connection from=":E3_21" to="E3D3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E3_12" to="E3E2" fromLane="0" toLane="1" via=":E3_22_0" dir="r" state="m"/>
    <connection from=":E3_22" to="E3E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_13" to="E3right3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_13" to="E3right3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E3_15" to="E3E4" fromLane="0" toLane="2" via=":E3_23_0" dir="l" state="m"/>
    <connection from=":E3_23" to="E3E4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="1" via=":E4_16_0" dir="r" state="m"/>
    <connection from=":E4_16" to="E4D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E4_3" to="E4right4" fromLane="0" toLane="2" via=":E4_17_0" dir="l" state="m"/>
    <connection from=":E4_17" to="E4right4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E4_4" to="E4top4" fromLane="0" toLane="1" via=":E4_18_0" dir="r" state="m"/>
    <connection from=":E4_18" to="E4top4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E4_5" to="E4D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E4_5" to="E4D4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E4_7" to="E4E3" fromLane="0" toLane="2" via=":E4_19_0" dir="l" state="m"/>
    <connection from=":E4_19" to="E4E3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E4_8" to="E4right4" fromLane="0" toLane="1" via=":E4_20_0" dir="r" state="m"/>
    <connection from=":E4_20" to="E4right4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E4_9" to="E4top4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E4_9" to="E4top4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E4_11" to="E4D4" fromLane="0" toLane="2" via=":E4_21_0" dir="l" state="m"/>
    <connection from=":E4_21" to="E4D4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":E4_12" to="E4E3" fromLane="0" toLane="1" via=":E4_22_0" dir="r" state="m"/>
    <connection from=":E4_22" to="E4E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E4_13" to="E4right4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E4_13" to="E4right4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":E4_15" to="E4top4" fromLane="0" toLane="2" via=":E4_23_0" dir="l" state="m"/>
    <connection from=":E4_23" to="E4top4" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c1" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c2" to=":A0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_c3" to=":A0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to=":A0_c3" fromLane="0" toLane="0" tl="A0" linkIndex="19" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" tl="A0" linkIndex="16" dir="s" state="M"/>
    <connection from=":A0_w1" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w2" to=":A0_c1" fromLane="0" toLane="0" tl="A0" linkIndex="17" dir="s" state="M"/>
    <connection from=":A0_w2" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom0A0" to=":A0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w3" to=":A0_c2" fromLane="0" toLane="0" tl="A0" linkIndex="18" dir="s" state="M"/>
    <connection from=":A0_w3" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left0A0" to=":A0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c3" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c3" fromLane="0" toLane="0" tl="A1" linkIndex="19" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" tl="A1" linkIndex="16" dir="s" state="M"/>
    <connection from=":A1_w1" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" tl="A1" linkIndex="17" dir="s" state="M"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w3" to=":A1_c2" fromLane="0" toLane="0" tl="A1" linkIndex="18" dir="s" state="M"/>
    <connection from=":A1_w3" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left1A1" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c1" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c3" to=":A2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to=":A2_c3" fromLane="0" toLane="0" tl="A2" linkIndex="19" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" tl="A2" linkIndex="16" dir="s" state="M"/>
    <connection from=":A2_w1" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w2" to=":A2_c1" fromLane="0" toLane="0" tl="A2" linkIndex="17" dir="s" state="M"/>
    <connection from=":A2_w2" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w3" to=":A2_c2" fromLane="0" toLane="0" tl="A2" linkIndex="18" dir="s" state="M"/>
    <connection from=":A2_w3" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left2A2" to=":A2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c0" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c1" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c2" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c3" to=":A3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w0" to=":A3_c3" fromLane="0" toLane="0" tl="A3" linkIndex="19" dir="s" state="M"/>
    <connection from=":A3_w0" to="A3left3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A4A3" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w1" to=":A3_c0" fromLane="0" toLane="0" tl="A3" linkIndex="16" dir="s" state="M"/>
    <connection from=":A3_w1" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3A3" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w2" to=":A3_c1" fromLane="0" toLane="0" tl="A3" linkIndex="17" dir="s" state="M"/>
    <connection from=":A3_w2" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A3" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w3" to=":A3_c2" fromLane="0" toLane="0" tl="A3" linkIndex="18" dir="s" state="M"/>
    <connection from=":A3_w3" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left3A3" to=":A3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_c0" to=":A4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_c1" to=":A4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_c2" to=":A4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_c3" to=":A4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_w0" to=":A4_c3" fromLane="0" toLane="0" tl="A4" linkIndex="19" dir="s" state="M"/>
    <connection from=":A4_w0" to="A4left4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top0A4" to=":A4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_w1" to=":A4_c0" fromLane="0" toLane="0" tl="A4" linkIndex="16" dir="s" state="M"/>
    <connection from=":A4_w1" to="A4top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4A4" to=":A4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_w2" to=":A4_c1" fromLane="0" toLane="0" tl="A4" linkIndex="17" dir="s" state="M"/>
    <connection from=":A4_w2" to="A4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A4" to=":A4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_w3" to=":A4_c2" fromLane="0" toLane="0" tl="A4" linkIndex="18" dir="s" state="M"/>
    <connection from=":A4_w3" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="left4A4" to=":A4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c3" to=":B0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c3" fromLane="0" toLane="0" tl="B0" linkIndex="19" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" tl="B0" linkIndex="16" dir="s" state="M"/>
    <connection from=":B0_w1" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" tl="B0" linkIndex="17" dir="s" state="M"/>
    <connection from=":B0_w2" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom1B0" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w3" to=":B0_c2" fromLane="0" toLane="0" tl="B0" linkIndex="18" dir="s" state="M"/>
    <connection from=":B0_w3" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" tl="B1" linkIndex="19" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" tl="B1" linkIndex="16" dir="s" state="M"/>
    <connection from=":B1_w1" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" tl="B1" linkIndex="17" dir="s" state="M"/>
    <connection from=":B1_w2" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" tl="B1" linkIndex="18" dir="s" state="M"/>
    <connection from=":B1_w3" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c3" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c3" fromLane="0" toLane="0" tl="B2" linkIndex="19" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" tl="B2" linkIndex="16" dir="s" state="M"/>
    <connection from=":B2_w1" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" tl="B2" linkIndex="17" dir="s" state="M"/>
    <connection from=":B2_w2" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w3" to=":B2_c2" fromLane="0" toLane="0" tl="B2" linkIndex="18" dir="s" state="M"/>
    <connection from=":B2_w3" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c0" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c1" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c2" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w0" to=":B3_c3" fromLane="0" toLane="0" tl="B3" linkIndex="19" dir="s" state="M"/>
    <connection from=":B3_w0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4B3" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w1" to=":B3_c0" fromLane="0" toLane="0" tl="B3" linkIndex="16" dir="s" state="M"/>
    <connection from=":B3_w1" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w2" to=":B3_c1" fromLane="0" toLane="0" tl="B3" linkIndex="17" dir="s" state="M"/>
    <connection from=":B3_w2" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w3" to=":B3_c2" fromLane="0" toLane="0" tl="B3" linkIndex="18" dir="s" state="M"/>
    <connection from=":B3_w3" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3B3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c0" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c1" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c2" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c3" to=":B4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w0" to=":B4_c3" fromLane="0" toLane="0" tl="B4" linkIndex="19" dir="s" state="M"/>
    <connection from=":B4_w0" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top1B4" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w1" to=":B4_c0" fromLane="0" toLane="0" tl="B4" linkIndex="16" dir="s" state="M"/>
    <connection from=":B4_w1" to="B4top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4B4" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w2" to=":B4_c1" fromLane="0" toLane="0" tl="B4" linkIndex="17" dir="s" state="M"/>
    <connection from=":B4_w2" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B4" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w3" to=":B4_c2" fromLane="0" toLane="0" tl="B4" linkIndex="18" dir="s" state="M"/>
    <connection from=":B4_w3" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A4B4" to=":B4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c1" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c2" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c3" to=":C0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to=":C0_c3" fromLane="0" toLane="0" tl="C0" linkIndex="19" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" tl="C0" linkIndex="16" dir="s" state="M"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w2" to=":C0_c1" fromLane="0" toLane="0" tl="C0" linkIndex="17" dir="s" state="M"/>
    <connection from=":C0_w2" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom2C0" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w3" to=":C0_c2" fromLane="0" toLane="0" tl="C0" linkIndex="18" dir="s" state="M"/>
    <connection from=":C0_w3" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c3" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c3" fromLane="0" toLane="0" tl="C1" linkIndex="19" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" tl="C1" linkIndex="16" dir="s" state="M"/>
    <connection from=":C1_w1" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" tl="C1" linkIndex="17" dir="s" state="M"/>
    <connection from=":C1_w2" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w3" to=":C1_c2" fromLane="0" toLane="0" tl="C1" linkIndex="18" dir="s" state="M"/>
    <connection from=":C1_w3" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c1" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c3" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c3" fromLane="0" toLane="0" tl="C2" linkIndex="19" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" tl="C2" linkIndex="16" dir="s" state="M"/>
    <connection from=":C2_w1" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" tl="C2" linkIndex="17" dir="s" state="M"/>
    <connection from=":C2_w2" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w3" to=":C2_c2" fromLane="0" toLane="0" tl="C2" linkIndex="18" dir="s" state="M"/>
    <connection from=":C2_w3" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c0" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c1" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c2" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w0" to=":C3_c3" fromLane="0" toLane="0" tl="C3" linkIndex="19" dir="s" state="M"/>
    <connection from=":C3_w0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4C3" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w1" to=":C3_c0" fromLane="0" toLane="0" tl="C3" linkIndex="16" dir="s" state="M"/>
    <connection from=":C3_w1" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3C3" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w2" to=":C3_c1" fromLane="0" toLane="0" tl="C3" linkIndex="17" dir="s" state="M"/>
    <connection from=":C3_w2" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C3" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w3" to=":C3_c2" fromLane="0" toLane="0" tl="C3" linkIndex="18" dir="s" state="M"/>
    <connection from=":C3_w3" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3C3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c0" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c1" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c2" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c3" to=":C4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w0" to=":C4_c3" fromLane="0" toLane="0" tl="C4" linkIndex="19" dir="s" state="M"/>
    <connection from=":C4_w0" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top2C4" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w1" to=":C4_c0" fromLane="0" toLane="0" tl="C4" linkIndex="16" dir="s" state="M"/>
    <connection from=":C4_w1" to="C4top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4C4" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w2" to=":C4_c1" fromLane="0" toLane="0" tl="C4" linkIndex="17" dir="s" state="M"/>
    <connection from=":C4_w2" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C4" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w3" to=":C4_c2" fromLane="0" toLane="0" tl="C4" linkIndex="18" dir="s" state="M"/>
    <connection from=":C4_w3" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4C4" to=":C4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c1" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c2" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c3" to=":D0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to=":D0_c3" fromLane="0" toLane="0" tl="D0" linkIndex="19" dir="s" state="M"/>
    <connection from=":D0_w0" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w1" to=":D0_c0" fromLane="0" toLane="0" tl="D0" linkIndex="16" dir="s" state="M"/>
    <connection from=":D0_w1" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0D0" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w2" to=":D0_c1" fromLane="0" toLane="0" tl="D0" linkIndex="17" dir="s" state="M"/>
    <connection from=":D0_w2" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom3D0" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w3" to=":D0_c2" fromLane="0" toLane="0" tl="D0" linkIndex="18" dir="s" state="M"/>
    <connection from=":D0_w3" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0D0" to=":D0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c0" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c2" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c3" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to=":D1_c3" fromLane="0" toLane="0" tl="D1" linkIndex="19" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w1" to=":D1_c0" fromLane="0" toLane="0" tl="D1" linkIndex="16" dir="s" state="M"/>
    <connection from=":D1_w1" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1D1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w2" to=":D1_c1" fromLane="0" toLane="0" tl="D1" linkIndex="17" dir="s" state="M"/>
    <connection from=":D1_w2" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0D1" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w3" to=":D1_c2" fromLane="0" toLane="0" tl="D1" linkIndex="18" dir="s" state="M"/>
    <connection from=":D1_w3" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c0" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c1" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c3" to=":D2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to=":D2_c3" fromLane="0" toLane="0" tl="D2" linkIndex="19" dir="s" state="M"/>
    <connection from=":D2_w0" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w1" to=":D2_c0" fromLane="0" toLane="0" tl="D2" linkIndex="16" dir="s" state="M"/>
    <connection from=":D2_w1" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2D2" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w2" to=":D2_c1" fromLane="0" toLane="0" tl="D2" linkIndex="17" dir="s" state="M"/>
    <connection from=":D2_w2" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w3" to=":D2_c2" fromLane="0" toLane="0" tl="D2" linkIndex="18" dir="s" state="M"/>
    <connection from=":D2_w3" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2D2" to=":D2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c0" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c1" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c2" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c3" to=":D3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w0" to=":D3_c3" fromLane="0" toLane="0" tl="D3" linkIndex="19" dir="s" state="M"/>
    <connection from=":D3_w0" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4D3" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w1" to=":D3_c0" fromLane="0" toLane="0" tl="D3" linkIndex="16" dir="s" state="M"/>
    <connection from=":D3_w1" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3D3" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w2" to=":D3_c1" fromLane="0" toLane="0" tl="D3" linkIndex="17" dir="s" state="M"/>
    <connection from=":D3_w2" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D3" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w3" to=":D3_c2" fromLane="0" toLane="0" tl="D3" linkIndex="18" dir="s" state="M"/>
    <connection from=":D3_w3" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3D3" to=":D3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c0" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c1" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c2" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c3" to=":D4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w0" to=":D4_c3" fromLane="0" toLane="0" tl="D4" linkIndex="19" dir="s" state="M"/>
    <connection from=":D4_w0" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top3D4" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w1" to=":D4_c0" fromLane="0" toLane="0" tl="D4" linkIndex="16" dir="s" state="M"/>
    <connection from=":D4_w1" to="D4top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4D4" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w2" to=":D4_c1" fromLane="0" toLane="0" tl="D4" linkIndex="17" dir="s" state="M"/>
    <connection from=":D4_w2" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D4" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w3" to=":D4_c2" fromLane="0" toLane="0" tl="D4" linkIndex="18" dir="s" state="M"/>
    <connection from=":D4_w3" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4D4" to=":D4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c1" to=":E0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c2" to=":E0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c3" to=":E0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w0" to=":E0_c3" fromLane="0" toLane="0" tl="E0" linkIndex="19" dir="s" state="M"/>
    <connection from=":E0_w0" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1E0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w1" to=":E0_c0" fromLane="0" toLane="0" tl="E0" linkIndex="16" dir="s" state="M"/>
    <connection from=":E0_w1" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right0E0" to=":E0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w2" to=":E0_c1" fromLane="0" toLane="0" tl="E0" linkIndex="17" dir="s" state="M"/>
    <connection from=":E0_w2" to="E0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bottom4E0" to=":E0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w3" to=":E0_c2" fromLane="0" toLane="0" tl="E0" linkIndex="18" dir="s" state="M"/>
    <connection from=":E0_w3" to="E0bottom4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0E0" to=":E0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c0" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c2" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c3" to=":E1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w0" to=":E1_c3" fromLane="0" toLane="0" tl="E1" linkIndex="19" dir="s" state="M"/>
    <connection from=":E1_w0" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2E1" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w1" to=":E1_c0" fromLane="0" toLane="0" tl="E1" linkIndex="16" dir="s" state="M"/>
    <connection from=":E1_w1" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right1E1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w2" to=":E1_c1" fromLane="0" toLane="0" tl="E1" linkIndex="17" dir="s" state="M"/>
    <connection from=":E1_w2" to="E1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0E1" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w3" to=":E1_c2" fromLane="0" toLane="0" tl="E1" linkIndex="18" dir="s" state="M"/>
    <connection from=":E1_w3" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1E1" to=":E1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c0" to=":E2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c1" to=":E2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c2" to=":E2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c3" to=":E2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w0" to=":E2_c3" fromLane="0" toLane="0" tl="E2" linkIndex="19" dir="s" state="M"/>
    <connection from=":E2_w0" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3E2" to=":E2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w1" to=":E2_c0" fromLane="0" toLane="0" tl="E2" linkIndex="16" dir="s" state="M"/>
    <connection from=":E2_w1" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right2E2" to=":E2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w2" to=":E2_c1" fromLane="0" toLane="0" tl="E2" linkIndex="17" dir="s" state="M"/>
    <connection from=":E2_w2" to="E2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1E2" to=":E2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w3" to=":E2_c2" fromLane="0" toLane="0" tl="E2" linkIndex="18" dir="s" state="M"/>
    <connection from=":E2_w3" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2E2" to=":E2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c0" to=":E3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c1" to=":E3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c2" to=":E3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c3" to=":E3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w0" to=":E3_c3" fromLane="0" toLane="0" tl="E3" linkIndex="19" dir="s" state="M"/>
    <connection from=":E3_w0" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4E3" to=":E3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w1" to=":E3_c0" fromLane="0" toLane="0" tl="E3" linkIndex="16" dir="s" state="M"/>
    <connection from=":E3_w1" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right3E3" to=":E3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w2" to=":E3_c1" fromLane="0" toLane="0" tl="E3" linkIndex="17" dir="s" state="M"/>
    <connection from=":E3_w2" to="E3right3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2E3" to=":E3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w3" to=":E3_c2" fromLane="0" toLane="0" tl="E3" linkIndex="18" dir="s" state="M"/>
    <connection from=":E3_w3" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3E3" to=":E3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c0" to=":E4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c1" to=":E4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c2" to=":E4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c3" to=":E4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w0" to=":E4_c3" fromLane="0" toLane="0" tl="E4" linkIndex="19" dir="s" state="M"/>
    <connection from=":E4_w0" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="top4E4" to=":E4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w1" to=":E4_c0" fromLane="0" toLane="0" tl="E4" linkIndex="16" dir="s" state="M"/>
    <connection from=":E4_w1" to="E4top4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="right4E4" to=":E4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w2" to=":E4_c1" fromLane="0" toLane="0" tl="E4" linkIndex="17" dir="s" state="M"/>
    <connection from=":E4_w2" to="E4right4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3E4" to=":E4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w3" to=":E4_c2" fromLane="0" toLane="0" tl="E4" linkIndex="18" dir="s" state="M"/>
    <connection from=":E4_w3" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4E4" to=":E4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
