<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2021-05-26 20:28:47 by Eclipse SUMO netedit Version 1.9.1
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="C:\Users\James\Dropbox\MATraffic\environments\ingolstadt7\ingolstadt7.net.xml"/>
    </input>

    <output>
        <output-file value="C:\Users\James\Dropbox\MATraffic\environments\ingolstadt7\ingolstadt7.net.xml"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
        <lefthand value="false"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
        <junctions.limit-turn-speed value="5.5"/>
        <rectangular-lane-cut value="false"/>
    </junctions>

    <pedestrian>
        <walkingareas value="false"/>
    </pedestrian>

    <report>
        <aggregate-warnings value="5"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-464198.88,-4952821.58" convBoundary="212886.36,451123.42,213809.54,452310.10" origBoundary="8.520516,43.618350,29.768112,49.031374" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.bridleway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.bus_guideway" priority="1" numLanes="1" speed="27.78" allow="bus" oneway="1"/>
    <type id="highway.cycleway" priority="1" numLanes="1" speed="8.33" allow="bicycle" oneway="1" width="1.00"/>
    <type id="highway.footway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.ford" priority="1" numLanes="1" speed="2.78" allow="army" oneway="1"/>
    <type id="highway.living_street" priority="3" numLanes="1" speed="2.78" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.motorway" priority="13" numLanes="2" speed="44.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="12" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.path" priority="1" numLanes="1" speed="2.78" allow="pedestrian bicycle" oneway="1" width="2.00"/>
    <type id="highway.pedestrian" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.primary" priority="9" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.primary_link" priority="8" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.raceway" priority="14" numLanes="2" speed="83.33" allow="vip" oneway="1"/>
    <type id="highway.residential" priority="4" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.secondary" priority="7" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.secondary_link" priority="6" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.service" priority="2" numLanes="1" speed="5.56" allow="pedestrian delivery bicycle" oneway="1"/>
    <type id="highway.stairs" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.step" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.steps" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.tertiary" priority="6" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.tertiary_link" priority="5" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.track" priority="1" numLanes="1" speed="5.56" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.trunk" priority="11" numLanes="2" speed="27.78" disallow="pedestrian bicycle tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.trunk_link" priority="10" numLanes="1" speed="22.22" disallow="pedestrian bicycle tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.unclassified" priority="5" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.unsurfaced" priority="1" numLanes="1" speed="8.33" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="railway.light_rail" priority="18" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.preserved" priority="15" numLanes="1" speed="27.78" allow="rail" oneway="1"/>
    <type id="railway.rail" priority="19" numLanes="1" speed="83.33" allow="rail rail_electric" oneway="1"/>
    <type id="railway.subway" priority="17" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.tram" priority="16" numLanes="1" speed="13.89" allow="tram" oneway="1"/>

    <edge id=":1195228772_0" function="internal">
        <lane id=":1195228772_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.47" shape="213048.20,451306.94 213047.96,451306.93 213047.80,451306.91 213047.64,451306.89 213047.41,451306.86"/>
        <lane id=":1195228772_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.47" shape="213048.37,451303.74 213048.23,451303.74 213048.13,451303.73 213048.03,451303.72 213047.90,451303.70"/>
        <lane id=":1195228772_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.47" shape="213048.54,451300.55 213048.49,451300.55 213048.46,451300.54 213048.42,451300.54 213048.38,451300.53"/>
    </edge>
    <edge id=":1200363932_0" function="internal">
        <lane id=":1200363932_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="19.06" shape="213010.40,451607.35 213004.89,451607.91 213001.06,451608.37 212997.47,451609.52 212992.70,451612.15"/>
        <lane id=":1200363932_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="19.06" shape="213009.52,451604.24 213003.75,451604.85 212999.75,451605.39 212996.00,451606.65 212991.01,451609.43"/>
    </edge>
    <edge id=":1200363932_2" function="internal">
        <lane id=":1200363932_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="18.47" shape="213006.04,451599.30 213002.34,451603.42 212999.89,451606.38 212997.19,451609.01 212992.70,451612.15"/>
        <lane id=":1200363932_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="18.47" shape="213003.67,451597.01 213001.39,451601.78 212998.95,451604.56 212995.71,451606.68 212991.01,451609.43"/>
    </edge>
    <edge id=":1200363969_0" function="internal">
        <lane id=":1200363969_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="9.03" shape="212989.44,451529.73 212988.55,451527.42 212987.13,451525.95 212985.19,451525.32 212982.73,451525.52"/>
    </edge>
    <edge id=":1200363969_1" function="internal">
        <lane id=":1200363969_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="13.85" shape="212989.44,451529.73 212988.51,451525.67 212987.94,451522.87 212987.52,451520.06 212987.03,451515.92"/>
        <lane id=":1200363969_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="13.85" shape="212992.56,451529.01 212991.65,451525.05 212991.10,451522.33 212990.69,451519.58 212990.20,451515.55"/>
    </edge>
    <edge id=":1200363969_3" function="internal">
        <lane id=":1200363969_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.81" length="9.13" shape="212982.01,451522.41 212984.43,451521.52 212986.07,451520.14 212986.94,451518.27 212987.03,451515.92"/>
    </edge>
    <edge id=":1200363973_0" function="internal">
        <lane id=":1200363973_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.10" shape="213003.70,451489.81 213004.11,451491.98 213005.19,451493.29 213006.36,451494.60 213007.03,451496.77"/>
        <lane id=":1200363973_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.10" shape="213000.51,451489.68 213000.91,451491.96 213001.99,451493.35 213003.16,451494.74 213003.84,451497.02"/>
        <lane id=":1200363973_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.10" shape="213000.51,451489.68 213000.42,451491.93 213000.41,451493.48 213000.48,451495.02 213000.64,451497.27"/>
        <lane id=":1200363973_0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.10" shape="213000.51,451489.68 212999.91,451492.09 212998.79,451493.60 212997.77,451495.11 212997.45,451497.52"/>
    </edge>
    <edge id=":1205464844_0" function="internal">
        <lane id=":1205464844_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.02" shape="213400.80,452101.64 213400.78,452109.66"/>
    </edge>
    <edge id=":1205464844_1" function="internal">
        <lane id=":1205464844_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.37" shape="213397.58,452109.63 213397.11,452107.18 213396.01,452105.65 213394.91,452104.12 213394.40,452101.67"/>
        <lane id=":1205464844_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.37" shape="213397.58,452109.63 213397.60,452101.65"/>
    </edge>
    <edge id=":1331204959_0" function="internal">
        <lane id=":1331204959_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="12.64" shape="212951.04,451610.12 212953.80,451607.82 212955.54,451606.08 212957.21,451604.25 212959.73,451601.67"/>
        <lane id=":1331204959_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="12.64" shape="212953.01,451612.64 212955.85,451610.28 212957.65,451608.49 212959.36,451606.61 212961.96,451603.97"/>
        <lane id=":1331204959_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="12.64" shape="212954.99,451615.16 212957.90,451612.73 212959.75,451610.91 212961.52,451608.98 212964.18,451606.27"/>
        <lane id=":1331204959_0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="12.64" shape="212956.96,451617.68 212959.96,451615.19 212961.86,451613.32 212963.68,451611.35 212966.41,451608.56"/>
    </edge>
    <edge id=":1331204959_4" function="internal">
        <lane id=":1331204959_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.49" length="9.72" shape="212956.96,451617.68 212959.37,451616.27 212961.54,451615.99 212963.48,451616.85 212965.18,451618.83"/>
    </edge>
    <edge id=":1331204963_0" function="internal">
        <lane id=":1331204963_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.34" shape="212973.98,451623.42 212965.92,451628.12"/>
        <lane id=":1331204963_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.34" shape="212972.37,451620.66 212964.30,451625.36"/>
    </edge>
    <edge id=":1331204963_2" function="internal">
        <lane id=":1331204963_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.81" length="8.76" shape="212965.29,451619.00 212966.94,451622.18 212967.60,451624.76 212967.26,451626.74 212965.92,451628.12"/>
        <lane id=":1331204963_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.90" length="8.76" shape="212965.29,451619.00 212966.21,451620.99 212966.35,451622.71 212965.71,451624.17 212964.30,451625.36"/>
    </edge>
    <edge id=":1387938626_0" function="internal">
        <lane id=":1387938626_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.19" shape="213080.62,451165.48 213079.76,451167.73 213079.52,451169.42 213079.28,451171.09 213078.39,451173.34"/>
        <lane id=":1387938626_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.19" shape="213077.77,451164.03 213076.91,451166.28 213076.67,451167.95 213076.43,451169.63 213075.55,451171.86"/>
        <lane id=":1387938626_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.19" shape="213077.77,451164.03 213076.47,451166.05 213075.25,451167.22 213074.03,451168.39 213072.71,451170.39"/>
    </edge>
    <edge id=":1526094877_0" function="internal">
        <lane id=":1526094877_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.34" length="23.38" shape="212932.23,451647.92 212926.31,451648.78 212921.63,451645.57 212919.67,451640.22 212921.93,451634.63"/>
        <lane id=":1526094877_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.96" length="14.72" shape="212931.21,451644.81 212927.41,451645.41 212924.29,451643.53 212922.89,451640.30 212924.24,451636.85"/>
        <lane id=":1526094877_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.12" length="10.30" shape="212931.21,451644.81 212928.58,451645.21 212926.48,451643.83 212925.57,451641.51 212926.55,451639.06"/>
        <lane id=":1526094877_0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.15" length="15.78" shape="212931.21,451644.81 212926.20,451647.42 212924.14,451647.70 212925.02,451645.65 212928.86,451641.28"/>
    </edge>
    <edge id=":1636343531_0" function="internal">
        <lane id=":1636343531_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.63" shape="213624.47,452138.36 213617.88,452134.14"/>
        <lane id=":1636343531_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.63" shape="213626.16,452135.65 213619.73,452131.53"/>
        <lane id=":1636343531_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.63" shape="213627.85,452132.93 213621.58,452128.91"/>
    </edge>
    <edge id=":1636343531_3" function="internal">
        <lane id=":1636343531_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.20" length="8.93" shape="213620.25,452142.36 213620.31,452139.54 213619.93,452137.23 213619.13,452135.43 213617.88,452134.14"/>
        <lane id=":1636343531_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.04" length="11.00" shape="213620.25,452142.36 213620.55,452137.99 213620.56,452134.73 213620.29,452132.57 213619.73,452131.53"/>
        <lane id=":1636343531_3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.99" length="13.55" shape="213620.25,452142.36 213620.61,452139.92 213621.26,452135.48 213621.73,452131.12 213621.58,452128.91"/>
    </edge>
    <edge id=":1833941877_0" function="internal">
        <lane id=":1833941877_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.31" shape="213170.66,451690.10 213168.36,451692.94 213166.75,451694.86 213165.24,451696.86 213163.27,451699.93"/>
    </edge>
    <edge id=":1833941877_1" function="internal">
        <lane id=":1833941877_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="5.71" shape="213163.87,451691.88 213165.27,451690.91 213166.22,451690.23 213167.06,451689.43 213168.14,451688.14"/>
    </edge>
    <edge id=":1833941883_0" function="internal">
        <lane id=":1833941883_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.32" shape="213130.44,451711.74 213123.67,451703.96"/>
        <lane id=":1833941883_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.32" shape="213132.86,451709.64 213126.08,451701.86"/>
    </edge>
    <edge id=":1833941883_2" function="internal">
        <lane id=":1833941883_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="10.89" length="10.99" shape="213130.91,451697.66 213132.30,451698.69 213134.51,451699.50 213137.52,451700.09 213141.34,451700.47"/>
    </edge>
    <edge id=":1833941883_3" function="internal">
        <lane id=":1833941883_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.32" shape="213130.91,451697.66 213137.68,451705.44"/>
        <lane id=":1833941883_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.32" shape="213128.50,451699.76 213135.27,451707.54"/>
    </edge>
    <edge id=":1833965838_0" function="internal">
        <lane id=":1833965838_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.49" shape="213558.86,452084.16 213559.69,452084.35"/>
        <lane id=":1833965838_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.49" shape="213558.26,452087.31 213558.86,452087.44"/>
        <lane id=":1833965838_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.49" shape="213557.67,452090.45 213558.03,452090.53"/>
        <lane id=":1833965838_0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.49" shape="213557.08,452093.60 213557.20,452093.63"/>
    </edge>
    <edge id=":2001713465_0" function="internal">
        <lane id=":2001713465_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="6.59" shape="213569.86,452107.48 213568.01,452107.09 213566.66,452107.22 213565.31,452107.38 213563.43,452107.07"/>
        <lane id=":2001713465_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="6.59" shape="213569.86,452107.48 213568.15,452106.61 213567.13,452105.69 213566.11,452104.80 213564.37,452104.01"/>
        <lane id=":2001713465_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="6.59" shape="213570.95,452104.47 213569.19,452103.58 213568.15,452102.65 213567.09,452101.75 213565.31,452100.95"/>
    </edge>
    <edge id=":247957651_0" function="internal">
        <lane id=":247957651_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.49" length="1.34" shape="213206.04,451896.69 213205.74,451896.95 213205.55,451897.15 213205.40,451897.38 213205.21,451897.73"/>
    </edge>
    <edge id=":247957651_1" function="internal">
        <lane id=":247957651_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="3.73" shape="213196.75,451893.18 213197.46,451891.91 213198.02,451891.07 213198.71,451890.35 213199.81,451889.39"/>
        <lane id=":247957651_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.86" length="3.73" shape="213199.57,451894.70 213200.10,451893.73 213200.53,451893.10 213201.06,451892.55 213201.89,451891.83"/>
        <lane id=":247957651_1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.49" length="3.73" shape="213202.39,451896.21 213202.75,451895.56 213203.04,451895.13 213203.40,451894.75 213203.96,451894.26"/>
    </edge>
    <edge id=":249176474_0" function="internal">
        <lane id=":249176474_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.37" length="9.56" shape="213189.29,451817.48 213188.28,451816.05 213186.57,451814.91 213184.14,451814.06 213181.00,451813.51"/>
    </edge>
    <edge id=":249176474_1" function="internal">
        <lane id=":249176474_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.16" shape="213189.29,451817.48 213183.53,451803.44"/>
        <lane id=":249176474_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.16" shape="213192.25,451816.26 213186.49,451802.23"/>
    </edge>
    <edge id=":249176474_3" function="internal">
        <lane id=":249176474_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.15" shape="213192.42,451799.81 213198.16,451813.82"/>
        <lane id=":249176474_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.15" shape="213189.46,451801.02 213195.21,451815.04"/>
    </edge>
    <edge id=":249176474_5" function="internal">
        <lane id=":249176474_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.13" length="7.75" shape="213189.46,451801.02 213191.10,451807.11 213190.80,451808.52"/>
    </edge>
    <edge id=":249176474_10" function="internal">
        <lane id=":249176474_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.13" length="12.61" shape="213190.80,451808.52 213190.24,451811.22 213186.87,451813.35 213181.00,451813.51"/>
    </edge>
    <edge id=":249176474_6" function="internal">
        <lane id=":249176474_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.93" length="10.14" shape="213180.05,451810.18 213182.72,451810.04 213184.19,451808.88 213184.46,451806.68 213183.53,451803.44"/>
        <lane id=":249176474_6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.81" length="13.82" shape="213180.05,451810.18 213184.27,451810.13 213186.75,451808.79 213187.49,451806.15 213186.49,451802.23"/>
    </edge>
    <edge id=":249176474_8" function="internal">
        <lane id=":249176474_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="18.60" shape="213180.05,451810.18 213187.73,451811.17 213193.31,451812.11 213196.79,451812.99 213198.16,451813.82"/>
        <lane id=":249176474_8_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="10.78" length="16.29" shape="213180.05,451810.18 213186.18,451811.09 213190.75,451812.20 213193.76,451813.52 213195.21,451815.04"/>
    </edge>
    <edge id=":267408897_0" function="internal">
        <lane id=":267408897_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.18" shape="213620.28,452032.79 213620.13,452035.69 213621.60,452037.80 213623.04,452039.89 213622.78,452042.74"/>
        <lane id=":267408897_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.18" shape="213620.28,452032.79 213619.77,452035.25 213620.15,452037.11 213620.49,452038.95 213619.89,452041.37"/>
        <lane id=":267408897_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.18" shape="213620.28,452032.79 213617.00,452039.99"/>
    </edge>
    <edge id=":267408897_3" function="internal">
        <lane id=":267408897_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.72" shape="213611.07,452037.18 213612.16,452035.18 213612.86,452033.80 213613.50,452032.38 213614.39,452030.29"/>
        <lane id=":267408897_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.72" shape="213613.97,452038.55 213615.07,452036.52 213615.78,452035.11 213616.43,452033.67 213617.33,452031.54"/>
    </edge>
    <edge id=":267408977_0" function="internal">
        <lane id=":267408977_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.50" shape="213144.61,451728.51 213143.46,451726.71 213142.55,451725.55 213141.56,451724.46 213140.12,451722.87"/>
        <lane id=":267408977_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.50" shape="213147.35,451726.85 213146.11,451724.91 213145.14,451723.66 213144.08,451722.49 213142.53,451720.77"/>
    </edge>
    <edge id=":267408977_2" function="internal">
        <lane id=":267408977_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.05" length="9.13" shape="213153.21,451714.89 213152.13,451717.16 213151.70,451719.36 213151.94,451721.49 213152.83,451723.54"/>
    </edge>
    <edge id=":267408977_3" function="internal">
        <lane id=":267408977_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.60" shape="213147.36,451716.57 213149.12,451718.53 213150.33,451719.89 213151.42,451721.32 213152.83,451723.54"/>
        <lane id=":267408977_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.60" shape="213144.95,451718.67 213146.60,451720.51 213147.74,451721.77 213148.76,451723.12 213150.09,451725.19"/>
    </edge>
    <edge id=":267517557_0" function="internal">
        <lane id=":267517557_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.05" length="4.66" width="2.00" shape="213628.52,452140.97 213627.55,452140.56 213626.55,452140.64 213625.54,452141.19 213624.51,452142.23"/>
    </edge>
    <edge id=":267517557_1" function="internal">
        <lane id=":267517557_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.72" shape="213628.52,452140.97 213624.64,452138.47"/>
        <lane id=":267517557_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.72" shape="213630.30,452138.31 213626.33,452135.75"/>
        <lane id=":267517557_1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.72" shape="213632.08,452135.65 213628.02,452133.04"/>
    </edge>
    <edge id=":267517558_0" function="internal">
        <lane id=":267517558_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.55" length="2.87" shape="213624.39,452142.39 213621.82,452143.66"/>
    </edge>
    <edge id=":267517558_1" function="internal">
        <lane id=":267517558_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="1.82" shape="213618.64,452143.33 213620.24,452142.46"/>
    </edge>
    <edge id=":267517561_0" function="internal">
        <lane id=":267517561_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.33" length="9.67" shape="213502.24,452092.46 213499.53,452092.24 213497.55,452092.98 213496.31,452094.69 213495.81,452097.37"/>
    </edge>
    <edge id=":267517561_1" function="internal">
        <lane id=":267517561_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.44" shape="213502.24,452092.46 213488.12,452089.10"/>
        <lane id=":267517561_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.44" shape="213502.95,452089.34 213488.91,452086.00"/>
        <lane id=":267517561_1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.44" shape="213503.66,452086.22 213489.69,452082.90"/>
    </edge>
    <edge id=":267517561_4" function="internal">
        <lane id=":267517561_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.40" length="10.13" shape="213492.61,452097.23 213492.44,452094.13 213491.64,452091.74 213490.20,452090.06 213488.12,452089.10"/>
    </edge>
    <edge id=":267782478_0" function="internal">
        <lane id=":267782478_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.51" shape="213267.24,452060.07 213264.87,452074.38"/>
    </edge>
    <edge id=":267782478_1" function="internal">
        <lane id=":267782478_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.96" length="14.49" shape="213267.24,452060.07 213266.06,452063.89 213263.95,452066.35 213260.90,452067.47 213256.91,452067.25"/>
    </edge>
    <edge id=":267782478_2" function="internal">
        <lane id=":267782478_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.46" length="9.17" shape="213257.54,452064.11 213260.07,452064.25 213262.00,452063.55 213263.34,452061.98 213264.08,452059.57"/>
    </edge>
    <edge id=":267782478_3" function="internal">
        <lane id=":267782478_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.11" length="14.30" shape="213257.54,452064.11 213261.30,452065.42 213263.77,452067.57 213264.96,452070.55 213264.87,452074.38"/>
    </edge>
    <edge id=":267782478_4" function="internal">
        <lane id=":267782478_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.64" length="9.24" shape="213261.71,452073.83 213261.77,452071.39 213260.98,452069.47 213259.36,452068.10 213256.91,452067.25"/>
    </edge>
    <edge id=":267782478_5" function="internal">
        <lane id=":267782478_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.46" shape="213261.71,452073.83 213264.08,452059.57"/>
    </edge>
    <edge id=":267782484_0" function="internal">
        <lane id=":267782484_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.10" length="11.56" shape="213263.82,452104.31 213260.71,452103.54 213258.67,452101.96 213257.70,452099.57 213257.79,452096.38"/>
    </edge>
    <edge id=":267782484_1" function="internal">
        <lane id=":267782484_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.36" length="6.12" shape="213260.94,452096.92 213260.90,452098.62 213261.41,452099.88 213262.49,452100.72 213264.13,452101.12"/>
    </edge>
    <edge id=":267782487_0" function="internal">
        <lane id=":267782487_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="213327.85,452107.48 213328.96,452108.39 213329.28,452109.23 213328.80,452109.99 213327.53,452110.66"/>
    </edge>
    <edge id=":32564121_0" function="internal">
        <lane id=":32564121_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.46" shape="213164.36,451761.19 213164.32,451761.10 213164.29,451761.04 213164.26,451760.99 213164.21,451760.90"/>
        <lane id=":32564121_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.46" shape="213167.24,451759.78 213167.16,451759.62 213167.10,451759.51 213167.04,451759.40 213166.95,451759.25"/>
    </edge>
    <edge id=":32564121_2" function="internal">
        <lane id=":32564121_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="1.03" shape="213172.42,451755.94 213172.60,451756.23 213172.72,451756.44 213172.83,451756.65 213172.99,451756.97"/>
        <lane id=":32564121_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="1.03" shape="213169.69,451757.59 213169.82,451757.82 213169.91,451757.98 213169.99,451758.14 213170.11,451758.37"/>
    </edge>
    <edge id=":32564122_0" function="internal">
        <lane id=":32564122_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.24" length="10.17" shape="213220.34,451893.16 213218.84,451890.65 213217.01,451889.50 213214.86,451889.71 213212.39,451891.27"/>
    </edge>
    <edge id=":32564122_1" function="internal">
        <lane id=":32564122_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="21.60" shape="213220.34,451893.16 213212.14,451873.16"/>
        <lane id=":32564122_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="21.60" shape="213223.29,451891.92 213215.11,451871.97"/>
    </edge>
    <edge id=":32564122_3" function="internal">
        <lane id=":32564122_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="21.49" shape="213221.05,451869.58 213229.19,451889.44"/>
        <lane id=":32564122_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="21.49" shape="213218.08,451870.77 213226.24,451890.68"/>
    </edge>
    <edge id=":32564122_5" function="internal">
        <lane id=":32564122_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.50" length="7.44" shape="213218.08,451870.77 213219.48,451876.43 213219.33,451878.04"/>
    </edge>
    <edge id=":32564122_9" function="internal">
        <lane id=":32564122_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.50" length="15.44" shape="213219.33,451878.04 213218.99,451881.73 213216.63,451886.68 213212.39,451891.27"/>
    </edge>
    <edge id=":32564122_6" function="internal">
        <lane id=":32564122_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.80" length="13.05" shape="213206.16,451883.97 213209.42,451880.84 213211.50,451877.99 213212.40,451875.43 213212.14,451873.16"/>
        <lane id=":32564122_6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.98" length="17.02" shape="213208.24,451886.41 213212.20,451882.48 213214.67,451878.77 213215.64,451875.26 213215.11,451871.97"/>
    </edge>
    <edge id=":32564122_8" function="internal">
        <lane id=":32564122_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.48" length="19.87" shape="213210.31,451888.84 213215.49,451885.39 213219.87,451884.54 213223.46,451886.31 213226.24,451890.68"/>
    </edge>
    <edge id=":32564123_0" function="internal">
        <lane id=":32564123_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.16" length="9.16" shape="213283.10,452015.05 213281.29,452013.45 213279.42,452013.00 213277.48,452013.72 213275.47,452015.59"/>
    </edge>
    <edge id=":32564123_1" function="internal">
        <lane id=":32564123_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="24.84" shape="213283.10,452015.05 213266.97,451995.77"/>
        <lane id=":32564123_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="24.84" shape="213285.17,452012.52 213269.42,451993.71"/>
    </edge>
    <edge id=":32564123_3" function="internal">
        <lane id=":32564123_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="23.29" shape="213274.32,451989.59 213278.92,451994.57 213282.53,451997.52 213286.43,452000.17 213291.92,452004.24"/>
        <lane id=":32564123_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="23.29" shape="213271.87,451991.65 213276.59,451996.77 213280.28,451999.81 213284.27,452002.54 213289.90,452006.72"/>
    </edge>
    <edge id=":32564123_5" function="internal">
        <lane id=":32564123_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="10.53" shape="213271.87,451991.65 213276.53,451998.41 213277.28,452000.61"/>
    </edge>
    <edge id=":32564123_11" function="internal">
        <lane id=":32564123_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.96" shape="213277.28,452000.61 213278.68,452004.66 213278.33,452010.38 213275.47,452015.59"/>
    </edge>
    <edge id=":32564123_6" function="internal">
        <lane id=":32564123_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.47" length="17.52" shape="213270.55,452011.50 213272.12,452008.35 213272.05,452004.68 213270.34,452000.48 213266.97,451995.77"/>
        <lane id=":32564123_6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.99" length="19.61" shape="213270.55,452011.50 213273.05,452007.28 213273.70,452002.91 213272.49,451998.39 213269.42,451993.71"/>
    </edge>
    <edge id=":32564123_8" function="internal">
        <lane id=":32564123_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="10.14" length="23.07" shape="213273.01,452013.55 213278.76,452007.46 213283.83,452003.88 213288.21,452002.81 213291.92,452004.24"/>
        <lane id=":32564123_8_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.51" length="20.21" shape="213273.01,452013.55 213277.87,452008.54 213282.30,452005.73 213286.31,452005.13 213289.90,452006.72"/>
        <lane id=":32564123_8_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.87" length="17.42" shape="213273.01,452013.55 213276.97,452009.62 213280.77,452007.58 213284.41,452007.44 213287.87,452009.20"/>
    </edge>
    <edge id=":371774881_0" function="internal">
        <lane id=":371774881_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.22" shape="213661.40,452158.78 213659.09,452157.48 213657.30,452157.03 213655.38,452156.91 213652.67,452156.57"/>
        <lane id=":371774881_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.22" shape="213663.21,452156.15 213660.58,452154.62 213658.55,452154.05 213656.36,452153.84 213653.27,452153.42"/>
        <lane id=":371774881_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.22" shape="213663.21,452156.15 213653.88,452150.25"/>
    </edge>
    <edge id=":371774881_3" function="internal">
        <lane id=":371774881_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.62" shape="213659.92,452143.84 213662.09,452145.80 213663.33,452147.42 213664.59,452149.01 213666.83,452150.87"/>
        <lane id=":371774881_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.62" shape="213656.95,452145.62 213659.46,452147.83 213660.94,452149.64 213662.43,452151.40 213665.02,452153.51"/>
    </edge>
    <edge id=":371775491_0" function="internal">
        <lane id=":371775491_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.28" shape="213484.76,452070.75 213485.05,452070.82"/>
        <lane id=":371775491_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.28" shape="213484.04,452073.87 213484.30,452073.93"/>
    </edge>
    <edge id=":89129116_0" function="internal">
        <lane id=":89129116_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.15" length="16.27" shape="213088.43,451294.31 213092.73,451296.07 213095.41,451299.60 213095.65,451303.20 213092.69,451305.22"/>
        <lane id=":89129116_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.30" length="11.53" shape="213088.43,451294.31 213091.37,451295.59 213093.03,451298.16 213092.98,451300.79 213090.78,451302.25"/>
        <lane id=":89129116_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="4.33" length="6.97" shape="213088.43,451294.31 213090.05,451295.11 213090.72,451296.72 213090.35,451298.37 213088.88,451299.28"/>
    </edge>
    <edge id=":cluster_1041665560_1641678966_0" function="internal">
        <lane id=":cluster_1041665560_1641678966_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.56" length="5.37" shape="212975.21,451421.77 212973.98,451427.00"/>
    </edge>
    <edge id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_0" function="internal">
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.55" length="11.91" shape="213046.54,451306.73 213043.36,451306.71 213040.86,451307.72 213039.04,451309.77 213037.91,451312.86"/>
    </edge>
    <edge id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_1" function="internal">
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.72" length="32.49" shape="213046.95,451303.55 213036.87,451300.88 213029.51,451297.35 213023.26,451294.19 213016.54,451292.66"/>
    </edge>
    <edge id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_2" function="internal">
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.12" length="29.55" shape="213047.36,451300.38 213038.67,451298.01 213032.93,451294.00 213030.17,451288.37 213030.37,451281.10"/>
    </edge>
    <edge id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_3" function="internal">
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.42" length="9.29" shape="213044.02,451283.94 213043.85,451286.51 213044.56,451288.45 213046.16,451289.77 213048.65,451290.46"/>
    </edge>
    <edge id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4" function="internal">
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="29.52" shape="213044.02,451283.94 213037.91,451312.86"/>
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="29.52" shape="213040.88,451283.29 213034.78,451312.18"/>
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="29.52" shape="213037.75,451282.64 213031.66,451311.49"/>
    </edge>
    <edge id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_7" function="internal">
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.72" length="12.52" shape="213037.75,451282.64 213035.57,451287.31 213031.30,451290.54 213029.37,451291.09"/>
    </edge>
    <edge id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_12" function="internal">
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.72" length="13.00" shape="213029.37,451291.09 213024.96,451292.33 213016.54,451292.66"/>
    </edge>
    <edge id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_8" function="internal">
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.52" length="18.34" shape="213019.67,451308.86 213020.75,451301.87 213020.59,451296.84 213019.19,451293.77 213016.54,451292.66"/>
    </edge>
    <edge id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_9" function="internal">
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="29.41" shape="213019.67,451308.86 213027.24,451280.45"/>
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="29.41" shape="213022.79,451309.54 213030.37,451281.10"/>
    </edge>
    <edge id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_11" function="internal">
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="12.46" length="17.44" shape="213025.92,451310.23 213029.11,451300.71 213033.55,451294.79"/>
    </edge>
    <edge id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_13" function="internal">
        <lane id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="12.46" length="16.22" shape="213033.55,451294.79 213033.96,451294.24 213040.47,451290.82 213048.65,451290.46"/>
    </edge>
    <edge id=":cluster_1526094852_194342371_0" function="internal">
        <lane id=":cluster_1526094852_194342371_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.37" shape="212972.13,451456.94 212963.15,451454.27"/>
    </edge>
    <edge id=":cluster_1526094852_194342371_1" function="internal">
        <lane id=":cluster_1526094852_194342371_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.56" length="8.96" shape="212969.96,451443.86 212969.71,451446.35 212970.27,451448.33 212971.64,451449.80 212973.82,451450.77"/>
    </edge>
    <edge id=":cluster_1526094852_194342371_2" function="internal">
        <lane id=":cluster_1526094852_194342371_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.62" length="13.49" shape="212969.96,451443.86 212968.49,451448.90 212966.86,451452.31 212965.09,451454.10 212963.15,451454.27"/>
    </edge>
    <edge id=":cluster_1526094852_194342371_3" function="internal">
        <lane id=":cluster_1526094852_194342371_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.17" shape="212965.09,451448.17 212973.82,451450.77"/>
        <lane id=":cluster_1526094852_194342371_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.17" shape="212964.12,451451.22 212972.98,451453.85"/>
    </edge>
    <edge id=":cluster_1757124350_1757124352_0" function="internal">
        <lane id=":cluster_1757124350_1757124352_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.80" shape="213078.04,451174.02 213075.73,451177.76 213073.78,451180.11 213071.95,451182.52 213070.03,451186.43"/>
        <lane id=":cluster_1757124350_1757124352_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.80" shape="213075.21,451172.53 213072.91,451176.25 213070.96,451178.59 213069.13,451180.98 213067.21,451184.88"/>
    </edge>
    <edge id=":cluster_1757124350_1757124352_2" function="internal">
        <lane id=":cluster_1757124350_1757124352_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.10" length="9.15" shape="213072.38,451171.03 213069.60,451174.34 213065.79,451175.56 213064.97,451175.41"/>
    </edge>
    <edge id=":cluster_1757124350_1757124352_8" function="internal">
        <lane id=":cluster_1757124350_1757124352_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.10" length="10.68" shape="213064.97,451175.41 213060.94,451174.69 213055.06,451171.72"/>
    </edge>
    <edge id=":cluster_1757124350_1757124352_3" function="internal">
        <lane id=":cluster_1757124350_1757124352_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.43" length="9.12" shape="213056.58,451168.90 213058.82,451169.87 213060.83,451169.82 213062.62,451168.76 213064.18,451166.68"/>
    </edge>
    <edge id=":cluster_1757124350_1757124352_4" function="internal">
        <lane id=":cluster_1757124350_1757124352_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="10.26" length="20.68" shape="213056.58,451168.90 213062.34,451173.09 213066.03,451177.15 213067.65,451181.08 213067.21,451184.88"/>
    </edge>
    <edge id=":cluster_1757124350_1757124352_5" function="internal">
        <lane id=":cluster_1757124350_1757124352_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.70" length="9.05" shape="213057.39,451179.45 213058.16,451177.19 213058.03,451175.15 213057.00,451173.33 213055.06,451171.72"/>
    </edge>
    <edge id=":cluster_1757124350_1757124352_6" function="internal">
        <lane id=":cluster_1757124350_1757124352_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.49" shape="213057.39,451179.45 213064.18,451166.68"/>
        <lane id=":cluster_1757124350_1757124352_6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.49" shape="213060.19,451181.00 213067.01,451168.18"/>
    </edge>
    <edge id=":cluster_1833965795_1833965819_0" function="internal">
        <lane id=":cluster_1833965795_1833965819_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.70" shape="213421.15,452072.21 213420.36,452071.99"/>
        <lane id=":cluster_1833965795_1833965819_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.70" shape="213421.87,452069.09 213421.19,452068.90"/>
        <lane id=":cluster_1833965795_1833965819_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.70" shape="213422.59,452065.97 213422.02,452065.82"/>
    </edge>
    <edge id=":cluster_1833965795_1833965819_3" function="internal">
        <lane id=":cluster_1833965795_1833965819_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.30" shape="213424.42,452056.91 213424.65,452056.97"/>
        <lane id=":cluster_1833965795_1833965819_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.30" shape="213423.59,452060.00 213423.94,452060.09"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_0" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.95" shape="213007.79,451453.44 213007.05,451457.73 213006.19,451460.62 213005.36,451463.50 213004.73,451467.80"/>
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.95" shape="213004.65,451452.70 213003.90,451457.13 213003.02,451460.10 213002.19,451463.08 213001.54,451467.52"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_2" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="10.12" length="12.87" shape="213001.51,451451.95 212999.42,451457.98 212995.11,451460.77 212993.76,451460.81"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_8" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="10.12" length="13.19" shape="212993.76,451460.81 212988.80,451460.98 212980.75,451459.29"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_3" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.46" length="9.14" shape="212982.43,451453.11 212984.93,451453.43 212986.91,451452.85 212988.35,451451.39 212989.27,451449.05"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_4" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.00" length="23.95" shape="212981.59,451456.20 212990.51,451459.00 212996.81,451461.82 213000.49,451464.66 213001.54,451467.52"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_5" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.50" length="10.85" shape="212987.75,451466.31 212987.51,451464.01 212986.27,451462.07 212984.01,451460.50 212980.75,451459.29"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_6" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.98" shape="212987.75,451466.31 212988.59,451461.31 212989.68,451457.99 212990.96,451454.70 212992.38,451449.79"/>
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.98" shape="212990.93,451466.59 212991.76,451461.72 212992.84,451458.50 212994.11,451455.30 212995.49,451450.53"/>
    </edge>
    <edge id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_0" function="internal">
        <lane id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="41.53" shape="213049.80,451631.00 213039.42,451619.78 213030.57,451611.95 213023.26,451607.51 213017.48,451606.46"/>
        <lane id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="44.62" shape="213052.22,451628.91 213041.25,451617.14 213031.73,451608.94 213023.67,451604.32 213017.07,451603.28"/>
    </edge>
    <edge id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_2" function="internal">
        <lane id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="100.33" shape="213054.65,451626.82 213038.97,451608.24 213020.05,451584.76 213003.34,451562.14 212994.24,451546.19"/>
        <lane id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="100.33" shape="213057.07,451624.73 213041.49,451606.32 213022.79,451583.21 213006.28,451560.98 212997.28,451545.20"/>
    </edge>
    <edge id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_4" function="internal">
        <lane id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="94.80" shape="213014.28,451539.67 213023.49,451560.78 213037.21,451584.80 213051.38,451606.47 213061.91,451620.54"/>
        <lane id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="94.80" shape="213011.24,451540.66 213020.54,451561.94 213034.48,451586.34 213048.86,451608.39 213059.49,451622.63"/>
    </edge>
    <edge id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_6" function="internal">
        <lane id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="47.68" shape="213008.20,451541.65 213012.26,451556.73 213013.87,451568.77 213013.12,451579.16 213010.12,451589.30"/>
        <lane id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="47.68" shape="213005.15,451542.64 213009.09,451556.95 213010.73,451568.30 213010.08,451578.19 213007.14,451588.13"/>
    </edge>
    <edge id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_8" function="internal">
        <lane id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="43.43" shape="212976.88,451584.08 212986.27,451573.01 212992.29,451563.01 212994.95,451554.06 212994.24,451546.19"/>
        <lane id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_8_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="46.85" shape="212979.20,451586.29 212989.12,451574.50 212995.45,451563.72 212998.17,451553.96 212997.28,451545.20"/>
    </edge>
    <edge id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_10" function="internal">
        <lane id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="98.54" shape="212981.51,451588.50 212999.39,451578.18 213018.58,451581.80 213039.34,451596.78 213061.91,451620.54"/>
        <lane id=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_10_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="93.00" shape="212983.83,451590.70 213000.34,451581.53 213018.37,451585.45 213038.05,451599.97 213059.49,451622.63"/>
    </edge>
    <edge id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_0" function="internal">
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="28.57" shape="213595.46,452119.48 213588.32,452115.16 213583.23,452112.52 213577.91,452110.38 213570.04,452107.55"/>
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="28.57" shape="213597.25,452116.83 213589.91,452112.38 213584.69,452109.66 213579.22,452107.46 213571.13,452104.54"/>
    </edge>
    <edge id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_2" function="internal">
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="12.67" length="18.72" shape="213599.04,452114.17 213588.61,452106.50 213584.90,452102.08"/>
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="12.19" length="17.85" shape="213599.04,452114.17 213589.80,452107.24 213585.93,452102.28"/>
    </edge>
    <edge id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_14" function="internal">
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="12.67" length="18.65" shape="213584.90,452102.08 213582.38,452099.07 213580.37,452091.89 213582.56,452084.97"/>
    </edge>
    <edge id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_15" function="internal">
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="12.19" length="16.68" shape="213585.93,452102.28 213584.42,452100.35 213582.90,452093.49 213585.26,452086.68"/>
    </edge>
    <edge id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_4" function="internal">
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.04" length="8.12" shape="213603.04,452097.99 213602.64,452100.33 213602.85,452102.32 213603.65,452103.97 213605.05,452105.27"/>
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.89" length="10.39" shape="213603.04,452097.99 213602.20,452101.71 213601.96,452104.61 213602.31,452106.68 213603.26,452107.92"/>
    </edge>
    <edge id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6" function="internal">
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="12.34" length="37.29" shape="213600.21,452096.19 213596.24,452104.49 213589.89,452109.15 213581.16,452110.17 213570.04,452107.55"/>
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.92" length="34.72" shape="213600.21,452096.19 213596.63,452103.14 213590.59,452106.85 213582.09,452107.32 213571.13,452104.54"/>
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="12.00" length="35.24" shape="213597.38,452094.39 213593.52,452103.07 213587.67,452108.16 213579.85,452109.65 213570.04,452107.55"/>
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.56" length="32.58" shape="213597.38,452094.39 213593.91,452101.73 213588.37,452105.86 213580.78,452106.80 213571.13,452104.54"/>
    </edge>
    <edge id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_10" function="internal">
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.22" length="8.75" shape="213575.26,452088.54 213577.34,452088.75 213579.24,452088.22 213580.98,452086.96 213582.56,452084.97"/>
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_10_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.70" length="13.07" shape="213574.17,452091.56 213577.43,452091.94 213580.37,452091.26 213582.98,452089.51 213585.26,452086.68"/>
    </edge>
    <edge id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_12" function="internal">
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="33.62" shape="213573.07,452094.58 213583.18,452096.92 213590.49,452098.44 213597.08,452100.70 213605.05,452105.27"/>
        <lane id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_12_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="33.62" shape="213571.97,452097.59 213581.82,452099.84 213588.90,452101.24 213595.35,452103.40 213603.26,452107.92"/>
    </edge>
    <edge id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_0" function="internal">
        <lane id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.04" length="11.38" shape="213410.67,452069.38 213408.12,452069.24 213406.07,452070.34 213404.52,452072.67 213403.48,452076.23"/>
    </edge>
    <edge id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_1" function="internal">
        <lane id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="18.46" shape="213411.44,452066.28 213406.10,452065.11 213402.36,452064.70 213398.62,452064.33 213393.26,452063.25"/>
        <lane id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="18.46" shape="213412.21,452063.17 213406.87,452062.00 213403.13,452061.59 213399.39,452061.22 213394.03,452060.15"/>
    </edge>
    <edge id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_3" function="internal">
        <lane id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="18.43" shape="213396.92,452048.50 213414.37,452054.42"/>
        <lane id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="18.43" shape="213396.15,452051.61 213413.60,452057.53"/>
    </edge>
    <edge id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_5" function="internal">
        <lane id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="10.86" length="8.65" shape="213395.38,452054.72 213400.23,452057.22 213402.01,452059.87"/>
    </edge>
    <edge id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_9" function="internal">
        <lane id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="10.86" length="16.85" shape="213402.01,452059.87 213403.19,452061.64 213404.28,452067.97 213403.48,452076.23"/>
    </edge>
    <edge id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_6" function="internal">
        <lane id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.05" length="13.75" shape="213397.19,452075.04 213397.68,452070.43 213397.18,452066.93 213395.71,452064.54 213393.26,452063.25"/>
        <lane id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.29" length="18.65" shape="213400.34,452075.63 213400.88,452069.68 213400.01,452065.11 213397.73,452061.94 213394.03,452060.15"/>
    </edge>
    <edge id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_8" function="internal">
        <lane id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="10.23" length="24.90" shape="213400.34,452075.63 213402.61,452066.84 213405.58,452060.89 213409.24,452057.79 213413.60,452057.53"/>
    </edge>
    <edge id=":gneJ127_0" function="internal">
        <lane id=":gneJ127_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.60" shape="213513.93,452077.75 213516.44,452077.84 213518.19,452077.13 213519.94,452076.42 213522.45,452076.51"/>
        <lane id=":gneJ127_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.60" shape="213513.93,452077.75 213521.71,452079.62"/>
        <lane id=":gneJ127_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.60" shape="213513.93,452077.75 213516.21,452078.81 213517.45,452080.24 213518.69,452081.67 213520.96,452082.73"/>
        <lane id=":gneJ127_0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.60" shape="213513.18,452080.86 213515.46,452081.93 213516.70,452083.35 213517.94,452084.78 213520.22,452085.84"/>
    </edge>
    <edge id=":gneJ136_0" function="internal">
        <lane id=":gneJ136_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.21" shape="213049.17,451252.00 213048.91,451254.40 213049.12,451256.08 213049.32,451257.76 213049.07,451260.16"/>
        <lane id=":gneJ136_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.21" shape="213049.17,451252.00 213048.42,451254.29 213047.55,451255.75 213046.68,451257.20 213045.94,451259.49"/>
        <lane id=":gneJ136_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.21" shape="213046.04,451251.34 213045.29,451253.63 213044.42,451255.08 213043.55,451256.54 213042.81,451258.83"/>
    </edge>
    <edge id=":gneJ14_0" function="internal">
        <lane id=":gneJ14_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="213270.70,452017.87 213269.78,452012.42"/>
        <lane id=":gneJ14_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="213270.70,452017.87 213270.90,452016.76 213271.14,452016.01 213271.54,452015.34 213272.25,452014.46"/>
    </edge>
    <edge id=":gneJ254_0" function="internal">
        <lane id=":gneJ254_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.86" shape="213067.61,451641.66 213065.04,451640.34 213062.52,451640.82 213060.01,451641.29 213057.50,451639.91"/>
        <lane id=":gneJ254_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.86" shape="213067.61,451641.66 213065.58,451640.18 213063.73,451639.77 213061.90,451639.35 213059.92,451637.82"/>
        <lane id=":gneJ254_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.86" shape="213067.61,451641.66 213062.34,451635.73"/>
        <lane id=":gneJ254_0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.86" shape="213069.97,451639.50 213064.76,451633.64"/>
    </edge>

    <edge id="-104010328" from="1200363969" to="320006202" priority="4" type="highway.residential" shape="212989.38,451522.35 212976.18,451525.39 212941.81,451530.77 212925.35,451533.16 212906.60,451534.67 212886.36,451535.12">
        <lane id="-104010328_0" index="0" allow="pedestrian" speed="13.89" length="97.42" width="2.00" shape="212983.31,451528.06 212976.98,451529.52 212942.44,451534.92 212925.82,451537.34 212906.82,451538.87 212886.45,451539.32"/>
        <lane id="-104010328_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="97.42" shape="212982.73,451525.52 212976.48,451526.96 212942.05,451532.35 212925.53,451534.75 212906.68,451536.27 212886.40,451536.72"/>
    </edge>
    <edge id="-164051413" from="cluster_274083968_cluster_1200364014_1200364088" to="cluster_1526094852_194342371" priority="6" type="highway.tertiary" shape="212983.02,451458.25 212968.39,451454.26">
        <lane id="-164051413_0" index="0" allow="pedestrian" speed="13.89" length="8.93" width="2.00" shape="212980.06,451461.80 212971.45,451459.45"/>
        <lane id="-164051413_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.93" shape="212980.75,451459.29 212972.13,451456.94"/>
    </edge>
    <edge id="-173169611#0" from="274081675" to="cluster_1757124350_1757124352" priority="5" type="highway.unclassified" shape="213001.50,451125.40 213016.24,451139.94 213025.32,451149.05 213036.31,451158.09 213056.68,451170.85 213062.13,451173.79">
        <lane id="-173169611#0_0" index="0" allow="pedestrian" speed="13.89" length="70.00" width="2.00" shape="213004.45,451122.41 213019.20,451136.96 213028.15,451145.94 213038.77,451154.67 213057.82,451166.61"/>
        <lane id="-173169611#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="70.00" shape="213002.62,451124.26 213017.37,451138.81 213026.40,451147.86 213037.25,451156.79 213056.58,451168.90"/>
    </edge>
    <edge id="-201089423#1" from="249176474" to="32564122" priority="7" type="highway.secondary" shape="213191.28,451809.71 213213.13,451862.73 213220.84,451881.96">
        <lane id="-201089423#1_0" index="0" allow="pedestrian" speed="13.89" length="60.28" width="2.00" shape="213200.57,451812.83 213219.99,451859.94 213223.46,451868.62"/>
        <lane id="-201089423#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="60.28" shape="213198.16,451813.82 213217.58,451860.92 213221.05,451869.58"/>
        <lane id="-201089423#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="60.28" shape="213195.21,451815.04 213214.61,451862.13 213218.08,451870.77"/>
    </edge>
    <edge id="-201089423#2" from="32564121" to="249176474" priority="7" type="highway.secondary" shape="213168.51,451758.74 213180.23,451782.69 213191.28,451809.71">
        <lane id="-201089423#2_0" index="0" allow="pedestrian" speed="13.89" length="47.06" width="2.00" shape="213175.32,451755.82 213186.99,451779.66 213194.82,451798.83"/>
        <lane id="-201089423#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="47.06" shape="213172.99,451756.97 213184.61,451780.72 213192.42,451799.81"/>
        <lane id="-201089423#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="47.06" shape="213170.11,451758.37 213181.69,451782.03 213189.46,451801.02"/>
    </edge>
    <edge id="-22716549#6" from="275309964" to="249176474" priority="4" type="highway.residential" shape="212917.39,451758.97 212923.09,451758.65 212935.16,451759.59 212974.37,451767.41 212998.81,451773.02 213023.12,451777.51 213089.33,451793.79 213120.28,451801.73 213162.47,451809.73 213183.24,451812.16 213191.28,451809.71">
        <lane id="-22716549#6_0" index="0" allow="pedestrian" speed="8.33" length="268.14" width="2.00" shape="212917.15,451754.78 212923.14,451754.44 212935.74,451755.42 212975.25,451763.30 212999.66,451768.91 213024.00,451773.40 213090.35,451789.72 213121.19,451797.63 213163.11,451805.58 213179.27,451807.47"/>
        <lane id="-22716549#6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="268.14" shape="212917.30,451757.37 212923.11,451757.05 212935.38,451758.00 212974.71,451765.85 212999.13,451771.45 213023.46,451775.95 213089.72,451792.24 213120.63,451800.17 213162.71,451808.15 213180.05,451810.18"/>
    </edge>
    <edge id="-24608844" from="267517558" to="267517536" priority="4" type="highway.residential">
        <lane id="-24608844_0" index="0" allow="pedestrian" speed="8.33" length="167.50" width="2.00" shape="213624.41,452143.92 213607.11,452310.53"/>
        <lane id="-24608844_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="167.50" shape="213621.82,452143.66 213604.52,452310.27"/>
    </edge>
    <edge id="-24608846#1" from="267517561" to="5320786662" priority="4" type="highway.residential">
        <lane id="-24608846#1_0" index="0" allow="pedestrian" speed="13.89" length="60.20" width="2.00" shape="213498.41,452097.48 213495.86,452157.63"/>
        <lane id="-24608846#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="60.20" shape="213495.81,452097.37 213493.26,452157.52"/>
    </edge>
    <edge id="-24634414#4" from="267782478" to="267782484" priority="4" type="highway.residential">
        <lane id="-24634414#4_0" index="0" allow="pedestrian" speed="8.33" length="22.88" width="2.00" shape="213267.43,452074.83 213263.51,452097.37"/>
        <lane id="-24634414#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="22.88" shape="213264.87,452074.38 213260.94,452096.92"/>
    </edge>
    <edge id="-24634414#5" from="32564123" to="267782478" priority="4" type="highway.residential" shape="213281.60,452005.70 213272.52,452016.64 213264.50,452067.15">
        <lane id="-24634414#5_0" index="0" allow="pedestrian" speed="8.33" length="44.82" width="2.00" shape="213277.47,452017.25 213276.49,452018.44 213269.81,452060.48"/>
        <lane id="-24634414#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="44.82" shape="213275.47,452015.59 213274.03,452017.32 213267.24,452060.07"/>
    </edge>
    <edge id="-24634415" from="267782487" to="267782484" priority="4" type="highway.residential">
        <lane id="-24634415_0" index="0" allow="pedestrian" speed="13.89" length="64.03" width="2.00" shape="213327.27,452113.25 213263.56,452106.89"/>
        <lane id="-24634415_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="64.03" shape="213327.53,452110.66 213263.82,452104.31"/>
    </edge>
    <edge id="-24693977#0" from="247957651" to="32564122" priority="6" type="highway.tertiary">
        <lane id="-24693977#0_0" index="0" allow="pedestrian" speed="13.89" length="8.35" width="2.00" shape="213198.12,451887.41 213204.47,451881.99"/>
        <lane id="-24693977#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.35" shape="213199.81,451889.39 213206.16,451883.97"/>
        <lane id="-24693977#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.35" shape="213201.89,451891.83 213208.24,451886.41"/>
        <lane id="-24693977#0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.35" shape="213203.96,451894.26 213210.31,451888.84"/>
    </edge>
    <edge id="-24693977#1" from="247957628" to="247957651" priority="6" type="highway.tertiary" shape="213157.53,451982.00 213172.02,451955.66 213185.80,451930.44 213204.26,451896.11">
        <lane id="-24693977#1_0" index="0" allow="pedestrian" speed="13.89" length="96.74" width="2.00" shape="213148.24,451976.89 213162.73,451950.56 213176.48,451925.39 213194.46,451891.95"/>
        <lane id="-24693977#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="96.74" shape="213150.52,451978.14 213165.01,451951.81 213178.77,451926.63 213196.75,451893.18"/>
        <lane id="-24693977#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="96.74" shape="213153.32,451979.69 213167.81,451953.35 213181.58,451928.15 213199.57,451894.70"/>
        <lane id="-24693977#1_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="96.74" shape="213156.13,451981.23 213170.62,451954.89 213184.39,451929.68 213202.39,451896.21"/>
    </edge>
    <edge id="-266565295#5" from="371774881" to="98101378" priority="7" type="highway.secondary" shape="213665.40,452155.71 213737.28,452205.11 213779.50,452232.27 213809.54,452248.72">
        <lane id="-266565295#5_0" index="0" allow="pedestrian" speed="13.89" length="172.76" width="2.00" shape="213668.31,452148.73 213741.38,452198.95 213783.28,452225.91 213813.09,452242.23"/>
        <lane id="-266565295#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="172.76" shape="213666.83,452150.87 213739.94,452201.11 213781.95,452228.14 213811.85,452244.51"/>
        <lane id="-266565295#5_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="172.76" shape="213665.02,452153.51 213738.17,452203.78 213780.32,452230.89 213810.31,452247.32"/>
    </edge>
    <edge id="-315358253#1" from="1205464844" to="267782490" priority="6" type="highway.tertiary" shape="213399.22,452105.64 213398.95,452135.28 213399.82,452173.63">
        <lane id="-315358253#1_0" index="0" allow="pedestrian" speed="13.89" length="63.90" width="2.00" shape="213403.38,452109.68 213403.15,452135.25 213404.02,452173.53"/>
        <lane id="-315358253#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="63.90" shape="213400.78,452109.66 213400.55,452135.27 213401.42,452173.59"/>
    </edge>
    <edge id="-315358253#2" from="cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950" to="1205464844" priority="6" type="highway.tertiary" shape="213401.91,452075.93 213399.89,452086.64 213399.17,452095.98 213399.22,452105.64">
        <lane id="-315358253#2_0" index="0" allow="pedestrian" speed="13.89" length="25.38" width="2.00" shape="213406.04,452076.71 213404.06,452087.19 213403.37,452096.13 213403.40,452101.62"/>
        <lane id="-315358253#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="25.38" shape="213403.48,452076.23 213401.48,452086.85 213400.77,452096.04 213400.80,452101.64"/>
    </edge>
    <edge id="-32124743" from="1833941883" to="267408977" priority="7" type="highway.secondary">
        <lane id="-32124743_0" index="0" allow="pedestrian" speed="13.89" length="14.74" width="2.00" shape="213139.65,451703.74 213149.32,451714.86"/>
        <lane id="-32124743_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.74" shape="213137.68,451705.44 213147.36,451716.57"/>
        <lane id="-32124743_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.74" shape="213135.27,451707.54 213144.95,451718.67"/>
    </edge>
    <edge id="-32124744" from="267408977" to="32564121" priority="7" type="highway.secondary">
        <lane id="-32124744_0" index="0" allow="pedestrian" speed="13.89" length="37.86" width="2.00" shape="213155.05,451722.19 213174.65,451754.59"/>
        <lane id="-32124744_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.86" shape="213152.83,451723.54 213172.42,451755.94"/>
        <lane id="-32124744_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.86" shape="213150.09,451725.19 213169.69,451757.59"/>
    </edge>
    <edge id="-32124745" from="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" to="1833941883" priority="7" type="highway.secondary" shape="213058.28,451623.68 213068.57,451635.60 213082.18,451650.50 213110.15,451681.10 213124.36,451697.44">
        <lane id="-32124745_0" index="0" allow="pedestrian" speed="13.89" length="103.49" width="2.00" shape="213063.88,451618.84 213074.10,451630.69 213087.64,451645.51 213115.67,451676.17 213132.88,451695.96"/>
        <lane id="-32124745_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="103.49" shape="213061.91,451620.54 213072.16,451632.41 213085.72,451647.26 213113.73,451677.91 213130.91,451697.66"/>
        <lane id="-32124745_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="103.49" shape="213059.49,451622.63 213069.77,451634.54 213083.36,451649.42 213111.34,451680.04 213128.50,451699.76"/>
    </edge>
    <edge id="-32978638#0" from="310446273" to="267408897" priority="6" type="highway.tertiary">
        <lane id="-32978638#0_0" index="0" allow="pedestrian" speed="13.89" length="49.29" width="2.00" shape="213641.95,451988.44 213622.67,452033.81"/>
        <lane id="-32978638#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="49.29" shape="213639.55,451987.43 213620.28,452032.79"/>
    </edge>
    <edge id="-32999434#1" from="32564122" to="32564123" priority="7" type="highway.secondary" shape="213220.84,451881.96 213227.79,451898.49 213258.44,451971.37 213267.98,451989.51 213281.60,452005.70">
        <lane id="-32999434#1_0" index="0" allow="pedestrian" speed="13.89" length="110.11" width="2.00" shape="213231.59,451888.43 213234.61,451895.62 213265.14,451968.21 213274.16,451985.36 213276.31,451987.91"/>
        <lane id="-32999434#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="110.11" shape="213229.19,451889.44 213232.21,451896.63 213262.78,451969.32 213271.99,451986.82 213274.32,451989.59"/>
        <lane id="-32999434#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="110.11" shape="213226.24,451890.68 213229.26,451897.87 213259.89,451970.69 213269.32,451988.61 213271.87,451991.65"/>
    </edge>
    <edge id="-37386279" from="267782478" to="267782476" priority="4" type="highway.residential" shape="213264.50,452067.15 213229.66,452060.11 213169.61,452049.39 213166.75,452049.92">
        <lane id="-37386279_0" index="0" allow="pedestrian" speed="13.89" length="90.91" width="2.00" shape="213256.39,452069.80 213228.87,452064.24 213169.62,452053.66 213167.52,452054.05"/>
        <lane id="-37386279_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="90.91" shape="213256.91,452067.25 213229.36,452061.68 213169.62,452051.02 213167.04,452051.49"/>
    </edge>
    <edge id="-653473569#5" from="cluster_1526094852_194342371" to="274041341" priority="6" type="highway.tertiary" shape="212968.39,451454.26 212933.48,451443.16 212893.09,451433.20">
        <lane id="-653473569#5_0" index="0" allow="pedestrian" speed="13.89" length="73.05" width="2.00" shape="212962.36,451456.75 212932.34,451447.20 212892.08,451437.28"/>
        <lane id="-653473569#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="73.05" shape="212963.15,451454.27 212933.05,451444.70 212892.71,451434.75"/>
    </edge>
    <edge id="-83304175#2" from="1833941877" to="gneJ182" priority="6" type="highway.tertiary" shape="213171.38,451686.57 213183.44,451671.06 213193.57,451661.62 213208.72,451656.59 213226.17,451653.96 213247.27,451653.76 213274.12,451653.38 213297.03,451652.03 213315.18,451648.41 213330.94,451643.47 213341.52,451638.46">
        <lane id="-83304175#2_0" index="0" allow="pedestrian" speed="8.33" length="189.34" width="2.00" shape="213166.08,451686.54 213180.33,451668.22 213191.38,451657.92 213207.74,451652.49 213225.84,451649.76 213247.22,451649.56 213273.97,451649.18 213296.49,451647.85 213314.14,451644.34 213329.41,451639.55 213339.72,451634.66"/>
        <lane id="-83304175#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="189.34" shape="213168.14,451688.14 213182.26,451669.98 213192.73,451660.21 213208.35,451655.03 213226.04,451652.36 213247.25,451652.16 213274.06,451651.78 213296.83,451650.44 213314.78,451646.86 213330.36,451641.98 213340.84,451637.01"/>
    </edge>
    <edge id="104010354" from="1200363969" to="cluster_274083968_cluster_1200364014_1200364088" priority="7" type="highway.secondary" spreadType="center" shape="212988.39,451522.47 212987.97,451518.88 212986.54,451506.43 212986.13,451492.17 212986.93,451477.51 212988.20,451467.67 212989.11,451459.40">
        <lane id="104010354_0" index="0" allow="pedestrian" speed="13.89" length="49.75" width="2.00" shape="212984.44,451516.22 212983.35,451506.66 212982.93,451492.13 212983.74,451477.22 212985.02,451467.29 212985.16,451466.09"/>
        <lane id="104010354_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="49.75" shape="212987.03,451515.92 212985.94,451506.47 212985.53,451492.16 212986.33,451477.46 212987.60,451467.60 212987.75,451466.31"/>
        <lane id="104010354_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="49.75" shape="212990.20,451515.55 212989.14,451506.24 212988.73,451492.20 212989.52,451477.75 212990.78,451467.98 212990.93,451466.59"/>
    </edge>
    <edge id="104010439#1" from="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" to="1200363932" priority="6" type="highway.secondary_link" spreadType="center" shape="213017.40,451605.86 213005.04,451607.43 212994.00,451610.58">
        <lane id="104010439#1_0" index="0" allow="pedestrian" speed="13.89" length="7.16" width="2.00" shape="213017.80,451609.03 213011.12,451609.88"/>
        <lane id="104010439#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.16" shape="213017.48,451606.46 213010.40,451607.35"/>
        <lane id="104010439#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.16" shape="213017.07,451603.28 213009.52,451604.24"/>
    </edge>
    <edge id="104010460#1" from="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" to="1200363932" priority="6" type="highway.secondary_link" spreadType="center" shape="213009.56,451589.08 213005.81,451598.68 212994.45,451610.32">
        <lane id="104010460#1_0" index="0" allow="pedestrian" speed="13.89" length="10.74" width="2.00" shape="213012.54,451590.24 213008.55,451600.45 213007.91,451601.10"/>
        <lane id="104010460#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.74" shape="213010.12,451589.30 213006.32,451599.01 213006.04,451599.30"/>
        <lane id="104010460#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.74" shape="213007.14,451588.13 213003.67,451597.01"/>
    </edge>
    <edge id="104010475#0" from="cluster_274083968_cluster_1200364014_1200364088" to="1200363973" priority="7" type="highway.secondary" spreadType="center" shape="213004.75,451460.73 213004.00,451469.28 213003.54,451479.21 213002.95,451493.49">
        <lane id="104010475#0_0" index="0" allow="pedestrian" speed="13.89" length="22.04" width="2.00" shape="213007.32,451468.03 213007.19,451469.49 213006.74,451479.35 213006.30,451489.92"/>
        <lane id="104010475#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="22.04" shape="213004.73,451467.80 213004.60,451469.32 213004.14,451479.24 213003.70,451489.81"/>
        <lane id="104010475#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="22.04" shape="213001.54,451467.52 213001.41,451469.11 213000.94,451479.10 213000.51,451489.68"/>
    </edge>
    <edge id="104012170" from="1200363973" to="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" priority="7" type="highway.secondary" spreadType="center" shape="213002.95,451493.37 213005.30,451523.62 213012.04,451545.24">
        <lane id="104012170_0" index="0" allow="pedestrian" speed="13.89" length="44.56" width="2.00" shape="213009.62,451496.57 213011.62,451522.40 213016.76,451538.86"/>
        <lane id="104012170_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="44.56" shape="213007.03,451496.77 213009.06,451522.90 213014.28,451539.67"/>
        <lane id="104012170_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="44.56" shape="213003.84,451497.02 213005.89,451523.51 213011.24,451540.66"/>
        <lane id="104012170_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="44.56" shape="213000.64,451497.27 213002.73,451524.11 213008.20,451541.65"/>
        <lane id="104012170_4" index="4" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="44.56" shape="212997.45,451497.52 212999.57,451524.72 213005.15,451542.64"/>
    </edge>
    <edge id="10425609#0" from="89129116" to="1195228772" priority="6" type="highway.tertiary" spreadType="center" shape="213098.82,451298.69 213092.29,451303.05 213071.04,451305.95 213048.08,451304.73">
        <lane id="10425609#0_0" index="0" allow="pedestrian" speed="13.89" length="43.58" width="2.00" shape="213094.19,451307.55 213094.04,451307.66 213071.24,451310.77 213048.06,451309.54"/>
        <lane id="10425609#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="43.58" shape="213092.69,451305.22 213071.13,451308.16 213048.20,451306.94"/>
        <lane id="10425609#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="43.58" shape="213090.78,451302.25 213071.00,451304.95 213048.37,451303.74"/>
        <lane id="10425609#0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="43.58" shape="213088.88,451299.28 213070.87,451301.73 213048.54,451300.55"/>
    </edge>
    <edge id="10425609#1" from="1195228772" to="cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126" priority="6" type="highway.tertiary" spreadType="center" shape="213047.98,451304.72 213036.65,451302.99">
        <lane id="10425609#1_0" index="0" allow="pedestrian" speed="13.89" length="0.92" width="2.00" shape="213047.02,451309.43 213046.21,451309.30"/>
        <lane id="10425609#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.92" shape="213047.41,451306.86 213046.54,451306.73"/>
        <lane id="10425609#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.92" shape="213047.90,451303.70 213046.95,451303.55"/>
        <lane id="10425609#1_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.92" shape="213048.38,451300.53 213047.36,451300.38"/>
    </edge>
    <edge id="118362731" from="1331204959" to="1331204963" priority="6" type="highway.secondary_link" spreadType="center" shape="212954.11,451612.82 212959.87,451612.84 212964.07,451615.14 212968.03,451621.54 212966.56,451626.72">
        <lane id="118362731_0" index="0" allow="pedestrian" speed="13.89" length="1.19" width="2.00" shape="212966.88,451616.63 212968.03,451618.49"/>
        <lane id="118362731_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="1.19" shape="212965.18,451618.83 212965.29,451619.00"/>
    </edge>
    <edge id="124812856#0" from="370357925" to="1387938626" priority="7" type="highway.secondary" spreadType="center" shape="213096.72,451124.19 213097.12,451131.60 213078.28,451168.77">
        <lane id="124812856#0_0" index="0" allow="pedestrian" speed="13.89" length="39.58" width="2.00" shape="213100.22,451129.74 213100.36,451132.28 213082.94,451166.65"/>
        <lane id="124812856#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="39.58" shape="213097.63,451129.88 213097.73,451131.73 213080.62,451165.48"/>
        <lane id="124812856#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="39.58" shape="213094.43,451130.06 213094.49,451131.05 213077.77,451164.03"/>
    </edge>
    <edge id="124812856#1" from="1387938626" to="cluster_1757124350_1757124352" priority="7" type="highway.secondary" spreadType="center" shape="213078.28,451168.78 213072.96,451179.03">
        <lane id="124812856#1_0" index="0" allow="pedestrian" speed="13.89" length="0.76" width="2.00" shape="213080.70,451174.54 213080.33,451175.24"/>
        <lane id="124812856#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.76" shape="213078.39,451173.34 213078.04,451174.02"/>
        <lane id="124812856#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.76" shape="213075.55,451171.86 213075.21,451172.53"/>
        <lane id="124812856#1_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.76" shape="213072.71,451170.39 213072.38,451171.03"/>
    </edge>
    <edge id="124812857#0" from="cluster_274083968_cluster_1200364014_1200364088" to="cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126" priority="7" type="highway.secondary" spreadType="center" shape="212989.13,451459.28 212994.06,451438.24 212998.98,451414.83 213006.48,451381.09 213021.86,451309.13">
        <lane id="124812857#0_0" index="0" allow="pedestrian" speed="13.89" length="143.49" width="2.00" shape="212986.74,451448.45 212989.37,451437.20 212994.29,451413.82 213001.79,451380.07 213017.13,451308.30"/>
        <lane id="124812857#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.49" shape="212989.27,451449.05 212991.91,451437.76 212996.83,451414.37 213004.33,451380.62 213019.67,451308.86"/>
        <lane id="124812857#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.49" shape="212992.38,451449.79 212995.04,451438.46 212999.96,451415.04 213007.46,451381.30 213022.79,451309.54"/>
        <lane id="124812857#0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.49" shape="212995.49,451450.53 212998.16,451439.15 213003.09,451415.72 213010.58,451381.98 213025.92,451310.23"/>
    </edge>
    <edge id="164051413" from="cluster_1526094852_194342371" to="cluster_274083968_cluster_1200364014_1200364088" priority="6" type="highway.tertiary" shape="212968.39,451454.26 212983.02,451458.25">
        <lane id="164051413_0" index="0" allow="pedestrian" speed="13.89" length="8.93" width="2.00" shape="212974.50,451448.26 212983.12,451450.61"/>
        <lane id="164051413_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.93" shape="212973.82,451450.77 212982.43,451453.11"/>
        <lane id="164051413_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.93" shape="212972.98,451453.85 212981.59,451456.20"/>
    </edge>
    <edge id="168702039#1" from="cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950" to="32564123" priority="7" type="highway.secondary" spreadType="center" shape="213393.40,452062.67 213356.48,452053.50 213336.43,452047.97 213317.94,452039.91 213303.52,452032.26 213289.77,452022.29 213277.94,452007.76">
        <lane id="168702039#1_0" index="0" allow="pedestrian" speed="13.89" length="122.44" width="2.00" shape="213392.63,452065.78 213355.67,452056.60 213335.36,452050.99 213316.55,452042.79 213301.82,452034.98 213287.55,452024.63 213281.43,452017.11"/>
        <lane id="168702039#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="122.44" shape="213393.26,452063.25 213356.33,452054.08 213336.23,452048.54 213317.68,452040.45 213303.20,452032.77 213289.35,452022.73 213283.10,452015.05"/>
        <lane id="168702039#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="122.44" shape="213394.03,452060.15 213357.14,452050.98 213337.30,452045.51 213319.07,452037.57 213304.90,452030.05 213291.57,452020.38 213285.17,452012.52"/>
    </edge>
    <edge id="168702040#1" from="cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468" to="2001713465" priority="7" type="highway.secondary" spreadType="center" shape="213582.72,452111.49 213567.82,452106.11">
        <lane id="168702040#1_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="2.00" shape="213569.16,452110.00 213568.97,452109.93"/>
        <lane id="168702040#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.20" shape="213570.04,452107.55 213569.86,452107.48"/>
        <lane id="168702040#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.20" shape="213571.13,452104.54 213570.95,452104.47"/>
    </edge>
    <edge id="168702040#2" from="2001713465" to="267517561" priority="7" type="highway.secondary" spreadType="center" shape="213567.87,452106.13 213555.35,452102.28 213494.41,452088.42">
        <lane id="168702040#2_0" index="0" allow="pedestrian" speed="13.89" length="63.06" width="2.00" shape="213562.67,452109.55 213554.11,452106.92 213501.66,452094.99"/>
        <lane id="168702040#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="63.06" shape="213563.43,452107.07 213554.78,452104.41 213502.24,452092.46"/>
        <lane id="168702040#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="63.06" shape="213564.37,452104.01 213555.61,452101.31 213502.95,452089.34"/>
        <lane id="168702040#2_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="63.06" shape="213565.31,452100.95 213556.43,452098.22 213503.66,452086.22"/>
    </edge>
    <edge id="168702040#3" from="267517561" to="cluster_1833965795_1833965819" priority="7" type="highway.secondary" spreadType="center" shape="213494.39,452088.41 213424.68,452070.87 213421.30,452069.97">
        <lane id="168702040#3_0" index="0" allow="pedestrian" speed="13.89" length="69.11" width="2.00" shape="213487.49,452091.62 213423.51,452075.52 213420.57,452074.74"/>
        <lane id="168702040#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="69.11" shape="213488.12,452089.10 213424.14,452073.00 213421.15,452072.21"/>
        <lane id="168702040#3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="69.11" shape="213488.91,452086.00 213424.92,452069.90 213421.87,452069.09"/>
        <lane id="168702040#3_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="69.11" shape="213489.69,452082.90 213425.71,452066.80 213422.59,452065.97"/>
    </edge>
    <edge id="168702040#4" from="cluster_1833965795_1833965819" to="cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950" priority="7" type="highway.secondary" spreadType="center" shape="213421.30,452069.97 213404.08,452065.33">
        <lane id="168702040#4_0" index="0" allow="pedestrian" speed="13.89" length="10.07" width="2.00" shape="213419.68,452074.51 213410.05,452071.91"/>
        <lane id="168702040#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.07" shape="213420.36,452071.99 213410.67,452069.38"/>
        <lane id="168702040#4_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.07" shape="213421.19,452068.90 213411.44,452066.28"/>
        <lane id="168702040#4_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.07" shape="213422.02,452065.82 213412.21,452063.17"/>
    </edge>
    <edge id="172488482#0" from="1833941877" to="267408977" priority="6" type="highway.tertiary" spreadType="center" shape="213172.23,451687.09 213160.02,451707.21 213155.40,451713.23 213148.42,451724.64">
        <lane id="172488482#0_0" index="0" allow="pedestrian" speed="8.33" length="18.06" width="2.00" shape="213165.49,451701.28 213161.34,451708.11 213156.72,451714.14 213155.43,451716.25"/>
        <lane id="172488482#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="18.06" shape="213163.27,451699.93 213159.19,451706.64 213154.57,451712.66 213153.21,451714.89"/>
    </edge>
    <edge id="172488483#0" from="1833941883" to="1833941877" priority="6" type="highway.tertiary" spreadType="center" shape="213124.62,451696.48 213133.74,451698.98 213143.41,451699.60 213151.55,451698.09 213158.41,451694.51 213170.80,451685.75">
        <lane id="172488483#0_0" index="0" allow="pedestrian" speed="8.33" length="23.53" width="2.00" shape="213142.04,451697.91 213143.31,451697.99 213151.02,451696.56 213157.57,451693.14 213162.37,451689.75"/>
        <lane id="172488483#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="23.53" shape="213141.34,451700.47 213143.47,451700.61 213151.88,451699.05 213158.93,451695.37 213163.87,451691.88"/>
    </edge>
    <edge id="201089423#0" from="32564122" to="249176474" priority="7" type="highway.secondary" shape="213220.84,451881.96 213213.13,451862.73 213191.28,451809.71">
        <lane id="201089423#0_0" index="0" allow="pedestrian" speed="13.89" length="60.19" width="2.00" shape="213209.73,451874.12 213206.27,451865.52 213186.89,451818.47"/>
        <lane id="201089423#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="60.19" shape="213212.14,451873.16 213208.68,451864.54 213189.29,451817.48"/>
        <lane id="201089423#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="60.19" shape="213215.11,451871.97 213211.65,451863.33 213192.25,451816.26"/>
    </edge>
    <edge id="201089423#2" from="249176474" to="32564121" priority="7" type="highway.secondary" shape="213191.28,451809.71 213180.23,451782.69 213168.51,451758.74">
        <lane id="201089423#2_0" index="0" allow="pedestrian" speed="13.89" length="46.44" width="2.00" shape="213181.12,451804.43 213173.47,451785.72 213162.03,451762.33"/>
        <lane id="201089423#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="46.44" shape="213183.53,451803.44 213175.85,451784.66 213164.36,451761.19"/>
        <lane id="201089423#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="46.44" shape="213186.49,451802.23 213178.77,451783.35 213167.24,451759.78"/>
    </edge>
    <edge id="201956810" from="cluster_1757124350_1757124352" to="274081675" priority="5" type="highway.unclassified" shape="213062.13,451173.79 213056.68,451170.85 213036.31,451158.09 213025.32,451149.05 213016.24,451139.94 213001.50,451125.40">
        <lane id="201956810_0" index="0" allow="pedestrian" speed="13.89" length="71.65" width="2.00" shape="213053.82,451174.02 213033.85,451161.51 213022.49,451152.16 213013.28,451142.92 212998.55,451128.39"/>
        <lane id="201956810_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="71.65" shape="213055.06,451171.72 213035.37,451159.39 213024.24,451150.24 213015.11,451141.07 213000.38,451126.54"/>
    </edge>
    <edge id="201956811#0" from="cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126" to="89129116" priority="6" type="highway.tertiary" spreadType="center" shape="213039.74,451288.30 213050.94,451289.75 213061.29,451291.44 213077.34,451292.58 213091.27,451293.50 213098.68,451296.95">
        <lane id="201956811#0_0" index="0" allow="pedestrian" speed="13.89" length="40.40" width="2.00" shape="213048.98,451287.88 213051.17,451288.17 213061.48,451289.85 213077.45,451290.98 213089.57,451291.78"/>
        <lane id="201956811#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="40.40" shape="213048.65,451290.46 213050.80,451290.74 213061.17,451292.43 213077.27,451293.58 213088.43,451294.31"/>
    </edge>
    <edge id="201956819#0" from="cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126" to="cluster_1757124350_1757124352" priority="7" type="highway.secondary" spreadType="center" shape="213024.88,451294.71 213028.25,451278.53 213032.11,451261.36 213036.45,451241.08 213039.65,451228.43 213041.89,451221.06 213044.28,451213.98 213054.71,451185.91 213061.24,451173.33">
        <lane id="201956819#0_0" index="0" allow="pedestrian" speed="13.89" length="105.66" width="2.00" shape="213024.69,451279.92 213025.12,451277.85 213028.98,451260.67 213033.33,451240.35 213036.57,451227.57 213038.84,451220.08 213041.26,451212.91 213051.78,451184.61 213055.11,451178.19"/>
        <lane id="201956819#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="105.66" shape="213027.24,451280.45 213027.66,451278.40 213031.52,451261.23 213035.87,451240.94 213039.07,451228.27 213041.32,451220.88 213043.71,451213.78 213054.16,451185.67 213057.39,451179.45"/>
        <lane id="201956819#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="105.66" shape="213030.37,451281.10 213030.79,451279.08 213034.65,451261.92 213038.98,451241.67 213042.16,451229.13 213044.37,451221.85 213046.73,451214.85 213057.09,451186.97 213060.19,451181.00"/>
    </edge>
    <edge id="201956820" from="cluster_1757124350_1757124352" to="370357925" priority="7" type="highway.secondary" spreadType="center" shape="213061.25,451173.32 213063.03,451169.96 213068.36,451160.46 213087.02,451129.07 213095.15,451123.42">
        <lane id="201956820_0" index="0" allow="pedestrian" speed="13.89" length="48.33" width="2.00" shape="213061.88,451165.47 213065.59,451158.86 213084.62,451126.84 213088.61,451124.07"/>
        <lane id="201956820_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="48.33" shape="213064.18,451166.68 213067.84,451160.16 213086.57,451128.65 213090.10,451126.20"/>
        <lane id="201956820_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="48.33" shape="213067.01,451168.18 213070.61,451161.76 213088.97,451130.88 213091.92,451128.83"/>
    </edge>
    <edge id="201956821#0" from="cluster_1757124350_1757124352" to="gneJ136" priority="7" type="highway.secondary" spreadType="center" shape="213072.94,451179.06 213070.73,451183.05 213067.73,451190.59 213053.90,451230.09 213050.18,451244.32 213047.75,451255.79">
        <lane id="201956821#0_0" index="0" allow="pedestrian" speed="13.89" length="68.95" width="2.00" shape="213072.32,451187.70 213070.73,451191.71 213056.96,451231.02 213053.29,451245.06 213051.71,451252.54"/>
        <lane id="201956821#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="68.95" shape="213070.03,451186.43 213068.29,451190.80 213054.47,451230.27 213050.76,451244.46 213049.17,451252.00"/>
        <lane id="201956821#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="68.95" shape="213067.21,451184.88 213065.29,451189.68 213051.41,451229.33 213047.65,451243.72 213046.04,451251.34"/>
    </edge>
    <edge id="201956821#1.68" from="gneJ136" to="cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126" priority="7" type="highway.secondary" spreadType="center" shape="213047.75,451255.79 213042.34,451281.24 213040.59,451289.50">
        <lane id="201956821#1.68_0" index="0" allow="pedestrian" speed="13.89" length="24.32" width="2.00" shape="213051.61,451260.70 213047.04,451282.24 213046.56,451284.47"/>
        <lane id="201956821#1.68_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="24.32" shape="213049.07,451260.16 213044.49,451281.70 213044.02,451283.94"/>
        <lane id="201956821#1.68_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="24.32" shape="213045.94,451259.49 213041.36,451281.03 213040.88,451283.29"/>
        <lane id="201956821#1.68_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="24.32" shape="213042.81,451258.83 213038.23,451280.37 213037.75,451282.64"/>
    </edge>
    <edge id="201963535" from="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" to="1200363969" priority="7" type="highway.secondary" spreadType="center" shape="212994.81,451546.00 212991.35,451535.36 212988.41,451522.57">
        <lane id="201963535_0" index="0" allow="pedestrian" speed="13.89" length="17.14" width="2.00" shape="212991.77,451546.99 212988.26,451536.21 212986.91,451530.31"/>
        <lane id="201963535_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="17.14" shape="212994.24,451546.19 212990.77,451535.52 212989.44,451529.73"/>
        <lane id="201963535_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="17.14" shape="212997.28,451545.20 212993.86,451534.67 212992.56,451529.01"/>
    </edge>
    <edge id="201963537#1" from="cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126" to="cluster_274083968_cluster_1200364014_1200364088" priority="7" type="highway.secondary" spreadType="center" shape="213035.76,451312.39 213021.61,451376.80 213013.79,451412.34 213008.35,451437.63 213005.86,451450.90 213004.74,451460.75">
        <lane id="201963537#1_0" index="0" allow="pedestrian" speed="13.89" length="143.76" width="2.00" shape="213040.45,451313.42 213026.30,451377.83 213018.48,451413.36 213013.06,451438.58 213010.61,451451.61 213010.33,451454.04"/>
        <lane id="201963537#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.76" shape="213037.91,451312.86 213023.76,451377.27 213015.94,451412.81 213010.51,451438.06 213008.04,451451.23 213007.79,451453.44"/>
        <lane id="201963537#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.76" shape="213034.78,451312.18 213020.63,451376.59 213012.81,451412.13 213007.37,451437.43 213004.87,451450.75 213004.65,451452.70"/>
        <lane id="201963537#1_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.76" shape="213031.66,451311.49 213017.51,451375.90 213009.69,451411.45 213004.23,451436.80 213001.70,451450.27 213001.51,451451.95"/>
    </edge>
    <edge id="202070434#0" from="1200363932" to="1331204963" priority="7" type="highway.secondary" spreadType="center" shape="212994.26,451610.47 212982.67,451617.68 212966.10,451627.31">
        <lane id="202070434#0_0" index="0" allow="pedestrian" speed="13.89" length="21.85" width="2.00" shape="212994.07,451614.36 212984.32,451620.42 212975.29,451625.67"/>
        <lane id="202070434#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="21.85" shape="212992.70,451612.15 212982.98,451618.19 212973.98,451623.42"/>
        <lane id="202070434#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="21.85" shape="212991.01,451609.43 212981.33,451615.45 212972.37,451620.66"/>
    </edge>
    <edge id="202070434#2" from="1331204963" to="1526094877" priority="7" type="highway.secondary" spreadType="center" shape="212966.11,451627.31 212935.31,451645.44 212925.92,451650.90 212908.90,451656.44">
        <lane id="202070434#2_0" index="0" allow="pedestrian" speed="13.89" length="39.03" width="2.00" shape="212967.24,451630.36 212936.93,451648.20 212933.06,451650.45"/>
        <lane id="202070434#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="39.03" shape="212965.92,451628.12 212935.61,451645.96 212932.23,451647.92"/>
        <lane id="202070434#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="39.03" shape="212964.30,451625.36 212933.99,451643.20 212931.21,451644.81"/>
    </edge>
    <edge id="22716549#0" from="249176474" to="275309964" priority="4" type="highway.residential" shape="213191.28,451809.71 213183.24,451812.16 213162.47,451809.73 213120.28,451801.73 213089.33,451793.79 213023.12,451777.51 212998.81,451773.02 212974.37,451767.41 212935.16,451759.59 212923.09,451758.65 212917.39,451758.97">
        <lane id="22716549#0_0" index="0" allow="pedestrian" speed="8.33" length="269.56" width="2.00" shape="213181.78,451816.22 213161.83,451813.88 213119.37,451805.83 213088.31,451797.86 213022.24,451781.62 212997.96,451777.13 212973.49,451771.52 212934.58,451763.76 212923.04,451762.86 212917.63,451763.16"/>
        <lane id="22716549#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="269.56" shape="213181.00,451813.51 213162.23,451811.31 213119.93,451803.29 213088.94,451795.34 213022.78,451779.07 212998.49,451774.59 212974.03,451768.97 212934.94,451761.18 212923.07,451760.25 212917.48,451760.57"/>
    </edge>
    <edge id="24599188#0.94" from="gneJ182" to="1833941877" priority="6" type="highway.tertiary" shape="213341.52,451638.46 213330.94,451643.47 213315.18,451648.41 213297.03,451652.03 213274.12,451653.38 213247.27,451653.76 213226.17,451653.96 213208.72,451656.59 213193.57,451661.62 213183.44,451671.06 213171.38,451686.57">
        <lane id="24599188#0.94_0" index="0" allow="pedestrian" speed="8.33" length="186.59" width="2.00" shape="213343.32,451642.26 213332.47,451647.39 213316.22,451652.48 213297.57,451656.21 213274.27,451657.58 213247.32,451657.96 213226.50,451658.16 213209.70,451660.69 213195.76,451665.32 213186.55,451673.90 213172.72,451691.70"/>
        <lane id="24599188#0.94_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="186.59" shape="213342.20,451639.91 213331.52,451644.96 213315.58,451649.96 213297.23,451653.62 213274.18,451654.98 213247.29,451655.36 213226.30,451655.56 213209.09,451658.15 213194.41,451663.03 213184.62,451672.14 213170.66,451690.10"/>
    </edge>
    <edge id="24608844" from="267517536" to="267517558" priority="4" type="highway.residential">
        <lane id="24608844_0" index="0" allow="pedestrian" speed="8.33" length="167.50" width="2.00" shape="213598.75,452309.67 213616.05,452143.06"/>
        <lane id="24608844_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="167.50" shape="213601.34,452309.93 213618.64,452143.33"/>
    </edge>
    <edge id="24608846#1" from="5320786662" to="267517561" priority="4" type="highway.residential">
        <lane id="24608846#1_0" index="0" allow="pedestrian" speed="13.89" length="60.20" width="2.00" shape="213487.46,452157.27 213490.02,452097.12"/>
        <lane id="24608846#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="60.20" shape="213490.06,452157.38 213492.61,452097.23"/>
    </edge>
    <edge id="24634414#4" from="267782484" to="267782478" priority="4" type="highway.residential">
        <lane id="24634414#4_0" index="0" allow="pedestrian" speed="8.33" length="22.88" width="2.00" shape="213255.23,452095.93 213259.15,452073.39"/>
        <lane id="24634414#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="22.88" shape="213257.79,452096.38 213261.71,452073.83"/>
    </edge>
    <edge id="24634414#5" from="267782478" to="gneJ14" priority="4" type="highway.residential">
        <lane id="24634414#5_0" index="0" allow="pedestrian" speed="8.33" length="42.22" width="2.00" shape="213261.52,452059.16 213268.14,452017.46"/>
        <lane id="24634414#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="42.22" shape="213264.08,452059.57 213270.70,452017.87"/>
    </edge>
    <edge id="24634414#5.51" from="gneJ14" to="32564123" priority="4" type="highway.residential">
        <lane id="24634414#5.51_0" index="0" allow="pedestrian" speed="8.33" length="1.19" width="2.00" shape="213267.78,452010.76 213268.55,452009.84"/>
        <lane id="24634414#5.51_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="1.19" shape="213269.78,452012.42 213270.55,452011.50"/>
        <lane id="24634414#5.51_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="1.19" shape="213272.25,452014.46 213273.01,452013.55"/>
    </edge>
    <edge id="24634415" from="267782484" to="267782487" priority="4" type="highway.residential">
        <lane id="24634415_0" index="0" allow="pedestrian" speed="13.89" length="64.03" width="2.00" shape="213264.39,452098.54 213328.11,452104.89"/>
        <lane id="24634415_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="64.03" shape="213264.13,452101.12 213327.85,452107.48"/>
    </edge>
    <edge id="24693977#0" from="32564122" to="247957651" priority="6" type="highway.tertiary">
        <lane id="24693977#0_0" index="0" allow="pedestrian" speed="13.89" length="8.35" width="2.00" shape="213214.08,451893.25 213207.73,451898.67"/>
        <lane id="24693977#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.35" shape="213212.39,451891.27 213206.04,451896.69"/>
    </edge>
    <edge id="24693977#1" from="247957651" to="247957628" priority="6" type="highway.tertiary" shape="213204.26,451896.11 213185.80,451930.44 213172.02,451955.66 213157.53,451982.00">
        <lane id="24693977#1_0" index="0" allow="pedestrian" speed="13.89" length="96.83" width="2.00" shape="213207.50,451898.96 213189.49,451932.44 213175.70,451957.68 213161.21,451984.02"/>
        <lane id="24693977#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="96.83" shape="213205.21,451897.73 213187.21,451931.20 213173.42,451956.43 213158.93,451982.77"/>
    </edge>
    <edge id="25145012#7" from="320006202" to="1200363969" priority="4" type="highway.residential" shape="212886.36,451535.12 212906.60,451534.67 212925.35,451533.16 212941.81,451530.77 212976.18,451525.39 212989.38,451522.35">
        <lane id="25145012#7_0" index="0" allow="pedestrian" speed="13.89" length="96.23" width="2.00" shape="212886.27,451530.92 212906.38,451530.47 212924.88,451528.98 212941.18,451526.62 212975.38,451521.26 212981.42,451519.87"/>
        <lane id="25145012#7_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="96.23" shape="212886.32,451533.52 212906.52,451533.07 212925.17,451531.57 212941.57,451529.19 212975.88,451523.82 212982.01,451522.41"/>
    </edge>
    <edge id="25149219#1" from="cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126" to="cluster_1041665560_1641678966" priority="2" type="highway.service" spreadType="center" shape="213016.50,451293.66 213009.91,451293.39 213006.92,451294.30 213003.42,451297.49 213001.25,451303.01 213000.94,451308.09 213001.65,451312.63 212999.88,451322.20 212976.18,451422.00">
        <lane id="25149219#1_0" index="0" allow="pedestrian" speed="5.56" length="141.96" width="2.00" shape="213016.43,451295.26 213010.12,451295.00 213007.73,451295.73 213004.77,451298.42 213002.83,451303.36 213002.55,451308.01 213003.27,451312.65 213001.45,451322.53 212977.74,451422.37"/>
        <lane id="25149219#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.56" length="141.96" shape="213016.54,451292.66 213009.78,451292.38 213006.41,451293.41 213002.57,451296.91 213000.26,451302.79 212999.94,451308.14 213000.64,451312.62 212998.90,451321.99 212975.21,451421.77"/>
    </edge>
    <edge id="266565295#5" from="98101378" to="371774881" priority="7" type="highway.secondary" shape="213809.54,452248.72 213779.50,452232.27 213737.28,452205.11 213665.40,452155.71">
        <lane id="266565295#5_0" index="0" allow="pedestrian" speed="13.89" length="173.69" width="2.00" shape="213805.99,452255.21 213775.72,452238.63 213733.18,452211.27 213659.92,452160.93"/>
        <lane id="266565295#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="173.69" shape="213807.23,452252.93 213777.05,452236.40 213734.62,452209.11 213661.40,452158.78"/>
        <lane id="266565295#5_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="173.69" shape="213808.77,452250.12 213778.68,452233.65 213736.39,452206.44 213663.21,452156.15"/>
    </edge>
    <edge id="27920078#0" from="1526094877" to="1331204959" priority="7" type="highway.secondary" spreadType="center" shape="212907.87,451654.80 212931.10,451630.55 212953.49,451613.03">
        <lane id="27920078#0_0" index="0" allow="pedestrian" speed="13.89" length="37.66" width="2.00" shape="212920.05,451632.84 212926.80,451625.79 212949.44,451608.07"/>
        <lane id="27920078#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.66" shape="212921.93,451634.63 212928.54,451627.72 212951.04,451610.12"/>
        <lane id="27920078#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.66" shape="212924.24,451636.85 212930.70,451630.10 212953.01,451612.64"/>
        <lane id="27920078#0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.66" shape="212926.55,451639.06 212932.85,451632.48 212954.99,451615.16"/>
        <lane id="27920078#0_4" index="4" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.66" shape="212928.86,451641.28 212935.00,451634.86 212956.96,451617.68"/>
    </edge>
    <edge id="27920078#1" from="1331204959" to="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" priority="7" type="highway.secondary" spreadType="center" shape="212953.41,451613.10 212967.28,451599.64 212979.63,451586.70">
        <lane id="27920078#1_0" index="0" allow="pedestrian" speed="13.89" length="24.71" width="2.00" shape="212957.92,451599.81 212962.73,451595.13 212975.00,451582.28"/>
        <lane id="27920078#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="24.71" shape="212959.73,451601.67 212964.58,451596.96 212976.88,451584.08"/>
        <lane id="27920078#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="24.71" shape="212961.96,451603.97 212966.85,451599.22 212979.20,451586.29"/>
        <lane id="27920078#1_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="24.71" shape="212964.18,451606.27 212969.13,451601.47 212981.51,451588.50"/>
        <lane id="27920078#1_4" index="4" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="24.71" shape="212966.41,451608.56 212971.40,451603.72 212983.83,451590.70"/>
    </edge>
    <edge id="285716192#0" from="1833941883" to="gneJ254" priority="7" type="highway.secondary" shape="213124.36,451697.44 213110.15,451681.10 213082.18,451650.50 213068.54,451635.56">
        <lane id="285716192#0_0" index="0" allow="pedestrian" speed="13.89" length="83.82" width="2.00" shape="213121.71,451705.67 213104.63,451686.03 213076.72,451655.49 213065.69,451643.41"/>
        <lane id="285716192#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="83.82" shape="213123.67,451703.96 213106.57,451684.29 213078.64,451653.74 213067.61,451641.66"/>
        <lane id="285716192#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="83.82" shape="213126.08,451701.86 213108.96,451682.16 213081.00,451651.58 213069.97,451639.50"/>
    </edge>
    <edge id="285716192#0.83" from="gneJ254" to="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" priority="7" type="highway.secondary" shape="213068.54,451635.56 213058.28,451623.68">
        <lane id="285716192#0.83_0" index="0" allow="pedestrian" speed="13.89" length="11.78" width="2.00" shape="213055.53,451641.61 213047.83,451632.70"/>
        <lane id="285716192#0.83_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.78" shape="213057.50,451639.91 213049.80,451631.00"/>
        <lane id="285716192#0.83_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.78" shape="213059.92,451637.82 213052.22,451628.91"/>
        <lane id="285716192#0.83_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.78" shape="213062.34,451635.73 213054.65,451626.82"/>
        <lane id="285716192#0.83_4" index="4" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.78" shape="213064.76,451633.64 213057.07,451624.73"/>
    </edge>
    <edge id="29236658#2" from="267517557" to="267517558" priority="1" type="highway.footway" spreadType="center">
        <lane id="29236658#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="2.78" length="0.20" width="2.00" shape="213624.51,452142.23 213624.39,452142.39"/>
    </edge>
    <edge id="315358253#1" from="267782490" to="1205464844" priority="6" type="highway.tertiary" shape="213399.82,452173.63 213398.95,452135.28 213399.22,452105.64">
        <lane id="315358253#1_0" index="0" allow="pedestrian" speed="13.89" length="64.09" width="2.00" shape="213395.62,452173.73 213394.75,452135.31 213394.98,452109.61"/>
        <lane id="315358253#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="64.09" shape="213398.22,452173.67 213397.35,452135.29 213397.58,452109.63"/>
    </edge>
    <edge id="315358253#2" from="1205464844" to="cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950" priority="6" type="highway.tertiary" shape="213399.22,452105.64 213399.17,452095.98 213399.89,452086.64 213401.91,452075.93">
        <lane id="315358253#2_0" index="0" allow="pedestrian" speed="13.89" length="26.81" width="2.00" shape="213391.80,452101.68 213391.77,452095.71 213392.54,452085.67 213394.64,452074.56"/>
        <lane id="315358253#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="26.81" shape="213394.40,452101.67 213394.37,452095.81 213395.12,452086.01 213397.19,452075.04"/>
        <lane id="315358253#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="26.81" shape="213397.60,452101.65 213397.57,452095.92 213398.30,452086.43 213400.34,452075.63"/>
    </edge>
    <edge id="32021112#0" from="267408897" to="cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468" priority="6" type="highway.tertiary" spreadType="center" shape="213622.69,452037.80 213609.84,452064.88 213601.53,452095.16">
        <lane id="32021112#0_0" index="0" allow="pedestrian" speed="13.89" length="58.66" width="2.00" shape="213625.13,452043.86 213614.36,452066.56 213605.33,452099.45"/>
        <lane id="32021112#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="58.66" shape="213622.78,452042.74 213611.91,452065.65 213603.04,452097.99"/>
        <lane id="32021112#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="58.66" shape="213619.89,452041.37 213608.90,452064.53 213600.21,452096.19"/>
        <lane id="32021112#0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="58.66" shape="213617.00,452039.99 213605.89,452063.41 213597.38,452094.39"/>
    </edge>
    <edge id="32124634" from="267517558" to="1636343531" priority="4" type="highway.residential" spreadType="center" shape="213618.75,452148.00 213620.13,452132.42">
        <lane id="32124634_0" index="0" allow="pedestrian" speed="8.33" length="0.10" width="2.00" shape="213617.65,452142.23 213617.66,452142.13"/>
        <lane id="32124634_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="0.10" shape="213620.24,452142.46 213620.25,452142.36"/>
    </edge>
    <edge id="32124637#0" from="267517557" to="1636343531" priority="7" type="highway.secondary" spreadType="center" shape="213628.09,452138.03 213620.60,452133.36">
        <lane id="32124637#0_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="2.00" shape="213623.26,452140.67 213623.09,452140.57"/>
        <lane id="32124637#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.20" shape="213624.64,452138.47 213624.47,452138.36"/>
        <lane id="32124637#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.20" shape="213626.33,452135.75 213626.16,452135.65"/>
        <lane id="32124637#0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.20" shape="213628.02,452133.04 213627.85,452132.93"/>
    </edge>
    <edge id="32124637#1" from="1636343531" to="cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468" priority="7" type="highway.secondary" spreadType="center" shape="213620.55,452133.33 213610.81,452126.44 213596.15,452117.32 213584.37,452112.18">
        <lane id="32124637#1_0" index="0" allow="pedestrian" speed="13.89" length="26.84" width="2.00" shape="213616.38,452136.26 213608.15,452130.44 213594.00,452121.64"/>
        <lane id="32124637#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="26.84" shape="213617.88,452134.14 213609.59,452128.27 213595.46,452119.48"/>
        <lane id="32124637#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="26.84" shape="213619.73,452131.53 213611.36,452125.61 213597.25,452116.83"/>
        <lane id="32124637#1_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="26.84" shape="213621.58,452128.91 213613.13,452122.94 213599.04,452114.17"/>
    </edge>
    <edge id="32124743" from="267408977" to="1833941883" priority="7" type="highway.secondary">
        <lane id="32124743_0" index="0" allow="pedestrian" speed="13.89" length="14.74" width="2.00" shape="213138.16,451724.58 213128.48,451713.45"/>
        <lane id="32124743_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.74" shape="213140.12,451722.87 213130.44,451711.74"/>
        <lane id="32124743_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.74" shape="213142.53,451720.77 213132.86,451709.64"/>
    </edge>
    <edge id="32124744" from="32564121" to="267408977" priority="7" type="highway.secondary">
        <lane id="32124744_0" index="0" allow="pedestrian" speed="13.89" length="37.86" width="2.00" shape="213161.98,451762.25 213142.39,451729.85"/>
        <lane id="32124744_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.86" shape="213164.21,451760.90 213144.61,451728.51"/>
        <lane id="32124744_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.86" shape="213166.95,451759.25 213147.35,451726.85"/>
    </edge>
    <edge id="32978638#0" from="267408897" to="310446273" priority="6" type="highway.tertiary">
        <lane id="32978638#0_0" index="0" allow="pedestrian" speed="13.89" length="49.29" width="2.00" shape="213611.99,452029.27 213631.27,451983.91"/>
        <lane id="32978638#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="49.29" shape="213614.39,452030.29 213633.66,451984.92"/>
        <lane id="32978638#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="49.29" shape="213617.33,452031.54 213636.61,451986.17"/>
    </edge>
    <edge id="32999110#0" from="32564123" to="cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950" priority="7" type="highway.secondary" spreadType="center" shape="213283.27,452000.14 213293.30,452008.16 213310.59,452020.70 213327.79,452030.31 213357.35,452040.24 213395.94,452050.52">
        <lane id="32999110#0_0" index="0" allow="pedestrian" speed="13.89" length="115.99" width="2.00" shape="213293.56,452002.23 213296.21,452004.34 213313.18,452016.65 213329.74,452025.90 213358.73,452035.64 213397.55,452045.98"/>
        <lane id="32999110#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="115.99" shape="213291.92,452004.24 213294.63,452006.41 213311.78,452018.84 213328.68,452028.29 213357.98,452038.13 213396.92,452048.50"/>
        <lane id="32999110#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="115.99" shape="213289.90,452006.72 213292.69,452008.96 213310.05,452021.54 213327.38,452031.23 213357.06,452041.20 213396.15,452051.61"/>
        <lane id="32999110#0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="115.99" shape="213287.87,452009.20 213290.75,452011.50 213308.32,452024.25 213326.08,452034.17 213356.14,452044.26 213395.38,452054.72"/>
    </edge>
    <edge id="32999434#0" from="32564123" to="32564122" priority="7" type="highway.secondary" shape="213281.60,452005.70 213267.98,451989.51 213258.44,451971.37 213227.79,451898.49 213220.84,451881.96">
        <lane id="32999434#0_0" index="0" allow="pedestrian" speed="13.89" length="112.89" width="2.00" shape="213264.98,451997.44 213261.80,451993.66 213251.74,451974.53 213220.97,451901.36 213217.95,451894.17"/>
        <lane id="32999434#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="112.89" shape="213266.97,451995.77 213263.97,451992.20 213254.10,451973.42 213223.37,451900.35 213220.34,451893.16"/>
        <lane id="32999434#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="112.89" shape="213269.42,451993.71 213266.64,451990.41 213256.99,451972.05 213226.32,451899.11 213223.29,451891.92"/>
    </edge>
    <edge id="32999435" from="371774881" to="267517557" priority="7" type="highway.secondary" spreadType="center" shape="213665.22,452156.69 213652.31,452154.26 213628.06,452138.01">
        <lane id="32999435_0" index="0" allow="pedestrian" speed="13.89" length="28.14" width="2.00" shape="213652.18,452159.12 213650.46,452158.80 213627.07,452143.12"/>
        <lane id="32999435_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="28.14" shape="213652.67,452156.57 213651.46,452156.34 213628.52,452140.97"/>
        <lane id="32999435_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="28.14" shape="213653.27,452153.42 213652.70,452153.32 213630.30,452138.31"/>
        <lane id="32999435_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="28.14" shape="213653.88,452150.25 213632.08,452135.65"/>
    </edge>
    <edge id="37386279" from="267782476" to="267782478" priority="4" type="highway.residential" shape="213166.75,452049.92 213169.61,452049.39 213229.66,452060.11 213264.50,452067.15">
        <lane id="37386279_0" index="0" allow="pedestrian" speed="13.89" length="93.15" width="2.00" shape="213165.98,452045.79 213169.60,452045.12 213230.45,452055.98 213258.06,452061.56"/>
        <lane id="37386279_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="93.15" shape="213166.46,452048.35 213169.60,452047.76 213229.96,452058.54 213257.54,452064.11"/>
    </edge>
    <edge id="391891458#0" from="cluster_1041665560_1641678966" to="cluster_1526094852_194342371" priority="2" type="highway.service" spreadType="center" shape="212974.95,451427.23 212970.76,451444.81">
        <lane id="391891458#0_0" index="0" allow="pedestrian" speed="5.56" length="17.33" width="2.00" shape="212976.51,451427.60 212972.49,451444.46"/>
        <lane id="391891458#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.56" length="17.33" shape="212973.98,451427.00 212969.96,451443.86"/>
    </edge>
    <edge id="402600768#0" from="cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950" to="cluster_1833965795_1833965819" priority="7" type="highway.secondary" spreadType="center" shape="213407.37,452053.31 213424.40,452057.52">
        <lane id="402600768#0_0" index="0" allow="pedestrian" speed="13.89" length="10.37" width="2.00" shape="213414.99,452051.90 213425.17,452054.41"/>
        <lane id="402600768#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.37" shape="213414.37,452054.42 213424.42,452056.91"/>
        <lane id="402600768#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.37" shape="213413.60,452057.53 213423.59,452060.00"/>
    </edge>
    <edge id="402600768#1" from="cluster_1833965795_1833965819" to="371775491" priority="7" type="highway.secondary" spreadType="center" shape="213424.38,452057.52 213484.76,452071.37">
        <lane id="402600768#1_0" index="0" allow="pedestrian" speed="13.89" length="61.67" width="2.00" shape="213425.23,452054.43 213485.34,452068.22"/>
        <lane id="402600768#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="61.67" shape="213424.65,452056.97 213484.76,452070.75"/>
        <lane id="402600768#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="61.67" shape="213423.94,452060.09 213484.04,452073.87"/>
    </edge>
    <edge id="51857516#1" from="cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468" to="371774881" priority="7" type="highway.secondary" spreadType="center" shape="213598.20,452101.42 213635.94,452126.62 213660.27,452144.86 213666.27,452155.21">
        <lane id="51857516#1_0" index="0" allow="pedestrian" speed="13.89" length="67.00" width="2.00" shape="213606.50,452103.12 213637.79,452124.01 213662.32,452142.40"/>
        <lane id="51857516#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="67.00" shape="213605.05,452105.27 213636.29,452126.13 213659.92,452143.84"/>
        <lane id="51857516#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="67.00" shape="213603.26,452107.92 213634.44,452128.74 213656.95,452145.62"/>
    </edge>
    <edge id="51857517#0" from="371775491" to="gneJ127" priority="7" type="highway.secondary" spreadType="center" shape="213484.77,452071.37 213517.68,452079.27">
        <lane id="51857517#0_0" index="0" allow="pedestrian" speed="13.89" length="29.70" width="2.00" shape="213485.66,452068.29 213514.54,452075.22"/>
        <lane id="51857517#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="29.70" shape="213485.05,452070.82 213513.93,452077.75"/>
        <lane id="51857517#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="29.70" shape="213484.30,452073.93 213513.18,452080.86"/>
    </edge>
    <edge id="51857517#0.33" from="gneJ127" to="1833965838" priority="7" type="highway.secondary" spreadType="center" shape="213517.68,452079.27 213537.36,452083.98 213558.32,452087.93">
        <lane id="51857517#0.33_0" index="0" allow="pedestrian" speed="13.89" length="37.37" width="2.00" shape="213523.06,452073.98 213538.70,452077.72 213559.34,452081.61"/>
        <lane id="51857517#0.33_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.37" shape="213522.45,452076.51 213538.15,452080.26 213558.86,452084.16"/>
        <lane id="51857517#0.33_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.37" shape="213521.71,452079.62 213537.49,452083.39 213558.26,452087.31"/>
        <lane id="51857517#0.33_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.37" shape="213520.96,452082.73 213536.82,452086.52 213557.67,452090.45"/>
        <lane id="51857517#0.33_4" index="4" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.37" shape="213520.22,452085.84 213536.15,452089.65 213557.08,452093.60"/>
    </edge>
    <edge id="51857517#1" from="1833965838" to="cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468" priority="7" type="highway.secondary" spreadType="center" shape="213558.39,452087.94 213581.36,452094.11">
        <lane id="51857517#1_0" index="0" allow="pedestrian" speed="13.89" length="15.84" width="2.00" shape="213560.36,452081.84 213576.15,452086.08"/>
        <lane id="51857517#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.84" shape="213559.69,452084.35 213575.26,452088.54"/>
        <lane id="51857517#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.84" shape="213558.86,452087.44 213574.17,452091.56"/>
        <lane id="51857517#1_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.84" shape="213558.03,452090.53 213573.07,452094.58"/>
        <lane id="51857517#1_4" index="4" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.84" shape="213557.20,452093.63 213571.97,452097.59"/>
    </edge>
    <edge id="51857518#1" from="cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468" to="267408897" priority="6" type="highway.tertiary" spreadType="center" shape="213581.96,452087.04 213600.31,452058.00 213613.67,452033.70">
        <lane id="51857518#1_0" index="0" allow="pedestrian" speed="13.89" length="55.70" width="2.00" shape="213580.37,452083.57 213597.55,452056.37 213608.72,452036.06"/>
        <lane id="51857518#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="55.70" shape="213582.56,452084.97 213599.79,452057.69 213611.07,452037.18"/>
        <lane id="51857518#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="55.70" shape="213585.26,452086.68 213602.55,452059.32 213613.97,452038.55"/>
    </edge>
    <edge id="653473569#5" from="274041341" to="cluster_1526094852_194342371" priority="6" type="highway.tertiary" shape="212893.09,451433.20 212933.48,451443.16 212968.39,451454.26">
        <lane id="653473569#5_0" index="0" allow="pedestrian" speed="13.89" length="73.55" width="2.00" shape="212894.86,451426.02 212935.49,451436.03 212965.88,451445.70"/>
        <lane id="653473569#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="73.55" shape="212894.24,451428.54 212934.78,451438.54 212965.09,451448.17"/>
        <lane id="653473569#5_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="73.55" shape="212893.47,451431.65 212933.91,451441.62 212964.12,451451.22"/>
    </edge>

    <tlLogic id="32564122" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="cluster_1757124350_1757124352" type="static" programID="0" offset="0">
        <phase duration="38" state="GGgrrGGG"/>
        <phase duration="3"  state="yygrryyy"/>
        <phase duration="6"  state="GGGrrrrr"/>
        <phase duration="3"  state="yyyrrrrr"/>
        <phase duration="37" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyyrr"/>
    </tlLogic>
    <tlLogic id="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" type="static" programID="0" offset="0">
        <phase duration="15" state="rrrrrrrrGGGG"/>
        <phase duration="3"  state="rrrrrrrrGGyy"/>
        <!-- <phase duration="25" state="rrrrrrGGGGrr"/> -->
        <phase duration="5"  state="rrrrGGGGGGrr"/>
        <phase duration="3"  state="rrrrGGyyyyrr"/>
        <phase duration="36" state="GGGGGGrrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="gneJ143" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrGGGGgGGGg"/>
        <phase duration="3"  state="rrryyyygyyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrG"/>
        <phase duration="3"  state="rrrrrrryrrry"/>
        <phase duration="37" state="GGGGrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="gneJ207" type="static" programID="0" offset="0">
        <phase duration="38" state="GGgGrGGG"/>
        <phase duration="3"  state="yygyryyy"/>
        <phase duration="6"  state="GGGrrrrr"/>
        <phase duration="3"  state="yyyrrrrr"/>
        <phase duration="37" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyyrr"/>
    </tlLogic>
    <tlLogic id="gneJ210" type="static" programID="0" offset="0">
        <phase duration="38" state="GGggrrrrrrGGGG"/>
        <phase duration="3"  state="yyggrrrrrryyyy"/>
        <phase duration="6"  state="GGGGrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrr"/>
        <phase duration="37" state="rrrrGGGGGGGGrr"/>
        <phase duration="3"  state="rrrryyyyyyyyrr"/>
    </tlLogic>
    <tlLogic id="gneJ260" type="static" programID="0" offset="0">
        <phase duration="38" state="GGGGGgrrr"/>
        <phase duration="3"  state="yyyyygrrr"/>
        <phase duration="6"  state="rrrGGGrrr"/>
        <phase duration="3"  state="rrryyyrrr"/>
        <phase duration="37" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>

    <junction id="1195228772" type="priority" x="213048.13" y="451303.73" incLanes="10425609#0_0 10425609#0_1 10425609#0_2 10425609#0_3" intLanes=":1195228772_0_0 :1195228772_0_1 :1195228772_0_2" shape="213048.00,451310.53 213048.62,451298.95 213046.87,451310.42 213047.29,451310.48 213047.43,451310.50 213047.58,451310.51">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1200363932" type="priority" x="212993.73" y="451609.62" incLanes="104010439#1_0 104010439#1_1 104010439#1_2 104010460#1_0 104010460#1_1 104010460#1_2" intLanes=":1200363932_0_0 :1200363932_0_1 :1200363932_2_0 :1200363932_2_1" shape="213011.40,451610.86 213009.07,451602.68 213008.36,451602.67 213008.22,451602.56 213008.22,451602.37 213008.36,451602.12 213008.63,451601.80 213002.42,451595.80 213000.93,451599.20 212999.48,451601.56 212997.87,451603.25 212995.91,451604.65 212993.41,451606.13 212990.16,451608.07 212994.60,451615.21 212997.80,451613.37 213000.32,451612.28 213002.53,451611.72 213004.85,451611.45 213007.68,451611.24">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1200363969" type="priority" x="212989.38" y="451522.35" incLanes="201963535_0 201963535_1 201963535_2 25145012#7_0 25145012#7_1" intLanes=":1200363969_0_0 :1200363969_1_0 :1200363969_1_1 :1200363969_3_0" shape="212985.93,451530.53 212994.12,451528.65 212993.47,451525.85 212993.01,451523.77 212992.68,451522.06 212992.40,451520.33 212992.13,451518.22 212991.79,451515.36 212983.45,451516.34 212983.30,451517.51 212983.00,451517.97 212982.55,451518.36 212981.95,451518.67 212981.20,451518.90 212983.53,451529.03 212984.67,451529.00 212985.11,451529.18 212985.47,451529.50 212985.74,451529.95">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0110" foes="0110" cont="0"/>
    </junction>
    <junction id="1200363973" type="priority" x="213001.95" y="451493.45" incLanes="104010475#0_0 104010475#0_1 104010475#0_2" intLanes=":1200363973_0_0 :1200363973_0_1 :1200363973_0_2 :1200363973_0_3" shape="212995.86,451497.64 213010.61,451496.49 213009.60,451493.99 213008.79,451493.23 213008.03,451492.47 213007.47,451491.46 213007.30,451489.96 212998.91,451489.61 212997.96,451492.65 212997.19,451493.63 212996.46,451494.61 212995.96,451495.86">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1205464844" type="priority" x="213399.22" y="452105.64" incLanes="-315358253#2_0 -315358253#2_1 315358253#1_0 315358253#1_1" intLanes=":1205464844_0_0 :1205464844_1_0 :1205464844_1_1" shape="213404.40,452101.62 213390.80,452101.69 213391.64,452104.69 213392.41,452105.64 213393.18,452106.60 213393.76,452107.83 213393.98,452109.60 213404.38,452109.69">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1331204959" type="priority" x="212954.11" y="451613.82" incLanes="27920078#0_0 27920078#0_1 27920078#0_2 27920078#0_3 27920078#0_4" intLanes=":1331204959_0_0 :1331204959_0_1 :1331204959_0_2 :1331204959_0_3 :1331204959_4_0" shape="212964.98,451622.78 212967.27,451615.37 212966.37,451613.24 212966.29,451612.26 212966.45,451611.35 212966.87,451610.50 212967.53,451609.71 212957.22,451599.09 212955.46,451600.86 212954.20,451602.23 212953.18,451603.36 212952.12,451604.46 212950.76,451605.71 212948.82,451607.28 212957.94,451618.94 212961.04,451616.78 212963.37,451615.74 212964.92,451615.82 212965.71,451617.02 212965.73,451619.34">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="1331204963" type="priority" x="212965.60" y="451626.45" incLanes="202070434#0_0 202070434#0_1 202070434#0_2 118362731_0 118362731_1" intLanes=":1331204963_0_0 :1331204963_0_1 :1331204963_2_0 :1331204963_2_1" shape="212975.79,451626.54 212971.57,451619.27 212970.71,451619.57 212970.32,451619.54 212969.96,451619.38 212969.64,451619.11 212969.34,451618.72 212962.51,451617.55 212964.03,451620.55 212964.34,451621.73 212964.35,451622.69 212964.07,451623.44 212963.48,451623.98 212967.74,451631.22">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1387938626" type="priority" x="213077.39" y="451168.32" incLanes="124812856#0_0 124812856#0_1 124812856#0_2" intLanes=":1387938626_0_0 :1387938626_0_1 :1387938626_0_2" shape="213083.83,451167.11 213076.34,451163.31 213074.63,451165.76 213073.83,451166.49 213073.02,451167.21 213072.19,451168.18 213071.29,451169.65 213081.59,451175.00 213082.60,451172.15 213082.72,451171.06 213082.85,451169.97 213083.15,451168.71">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1526094877" type="priority" x="212908.59" y="451655.49" incLanes="202070434#2_0 202070434#2_1 202070434#2_2" intLanes=":1526094877_0_0 :1526094877_0_1 :1526094877_0_2 :1526094877_0_3" shape="212933.38,451651.42 212930.70,451643.26 212930.01,451642.38 212919.33,451632.14 212903.23,451649.89 212894.51,451661.83 212893.16,451667.94 212899.19,451668.25 212912.60,451662.74">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1636343531" type="priority" x="213621.13" y="452132.51" incLanes="32124637#0_0 32124637#0_1 32124637#0_2 32124637#0_3 32124634_0 32124634_1" intLanes=":1636343531_0_0 :1636343531_0_1 :1636343531_0_2 :1636343531_3_0 :1636343531_3_1 :1636343531_3_2" shape="213623.25,452141.85 213629.39,452132.00 213622.50,452127.61 213615.81,452137.08 213616.45,452138.02 213616.63,452138.76 213616.73,452139.69 213616.74,452140.80 213616.66,452142.09 213621.84,452142.55 213622.06,452141.80 213622.26,452141.62 213622.53,452141.57 213622.86,452141.65">
        <request index="0" response="000000" foes="111000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000111" foes="000111" cont="0"/>
    </junction>
    <junction id="1833941877" type="right_before_left" x="213171.38" y="451686.57" incLanes="24599188#0.94_0 24599188#0.94_1 172488483#0_0 172488483#0_1" intLanes=":1833941877_0_0 :1833941877_1_0" shape="213173.50,451692.31 213165.29,451685.93 213164.17,451687.22 213163.72,451687.61 213163.22,451687.97 213162.61,451688.38 213161.79,451688.94 213164.79,451693.18 213165.02,451693.45 213164.68,451694.23 213164.05,451695.43 213163.13,451697.05 213161.90,451699.10 213166.35,451701.80 213167.69,451699.65 213168.76,451698.12 213169.71,451696.91 213170.71,451695.72 213171.92,451694.29">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1833941883" type="priority" x="213124.36" y="451697.44" incLanes="32124743_0 32124743_1 32124743_2 -32124745_0 -32124745_1 -32124745_2" intLanes=":1833941883_0_0 :1833941883_0_1 :1833941883_2_0 :1833941883_3_0 :1833941883_3_1" shape="213127.73,451714.11 213140.40,451703.08 213140.02,451702.46 213140.04,451702.26 213140.19,451702.12 213140.48,451702.05 213140.91,451702.05 213142.31,451696.92 213139.93,451696.74 213137.92,451696.52 213136.29,451696.27 213135.03,451695.98 213134.14,451695.66 213133.63,451695.30 213120.95,451706.32">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="1833965838" type="priority" x="213558.13" y="452088.91" incLanes="51857517#0.33_0 51857517#0.33_1 51857517#0.33_2 51857517#0.33_3 51857517#0.33_4" intLanes=":1833965838_0_0 :1833965838_0_1 :1833965838_0_2 :1833965838_0_3" shape="213556.78,452095.17 213560.62,452080.88 213559.52,452080.63">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="2001713465" type="priority" x="213568.16" y="452105.17" incLanes="168702040#1_0 168702040#1_1 168702040#1_2" intLanes=":2001713465_0_0 :2001713465_0_1 :2001713465_0_2" shape="213570.13,452111.41 213572.98,452103.51 213570.26,452102.09 213569.40,452101.39 213568.54,452100.71 213567.42,452100.05 213565.78,452099.42 213562.37,452110.51 213565.22,452110.96 213566.27,452110.89 213567.31,452110.84 213568.54,452110.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="247957628" type="dead_end" x="213157.53" y="451982.00" incLanes="24693977#1_0 24693977#1_1" intLanes="" shape="213157.53,451982.00 213162.09,451984.51 213157.53,451982.00"/>
    <junction id="247957651" type="priority" x="213204.26" y="451896.11" incLanes="24693977#0_0 24693977#0_1 -24693977#1_0 -24693977#1_1 -24693977#1_2 -24693977#1_3" intLanes=":247957651_0_0 :247957651_1_0 :247957651_1_1 :247957651_1_2" shape="213208.38,451899.43 213197.47,451886.65 213195.74,451888.19 213195.19,451888.80 213194.72,451889.46 213194.22,451890.31 213193.58,451891.48">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="249176474" type="priority" x="213191.28" y="451809.71" incLanes="201089423#0_0 201089423#0_1 201089423#0_2 -201089423#2_0 -201089423#2_1 -201089423#2_2 -22716549#6_0 -22716549#6_1" intLanes=":249176474_0_0 :249176474_1_0 :249176474_1_1 :249176474_3_0 :249176474_3_1 :249176474_10_0 :249176474_6_0 :249176474_6_1 :249176474_8_0 :249176474_8_1" shape="213185.96,451818.85 213201.49,451812.45 213195.75,451798.45 213180.20,451804.81 213180.40,451805.81 213180.27,451806.14 213179.99,451806.35 213179.56,451806.44 213178.97,451806.42 213182.08,451817.26 213184.02,451817.61 213184.75,451817.86 213185.31,451818.14 213185.72,451818.47">
        <request index="0" response="0000000000" foes="0000100000" cont="0"/>
        <request index="1" response="0000000000" foes="1111100000" cont="0"/>
        <request index="2" response="0000000000" foes="1111100000" cont="0"/>
        <request index="3" response="0000000000" foes="1100000000" cont="0"/>
        <request index="4" response="0000000000" foes="1100000000" cont="0"/>
        <request index="5" response="0000000111" foes="1100000111" cont="1"/>
        <request index="6" response="0000000110" foes="0000000110" cont="0"/>
        <request index="7" response="0000000110" foes="0000000110" cont="0"/>
        <request index="8" response="0000111110" foes="0000111110" cont="0"/>
        <request index="9" response="0000111110" foes="0000111110" cont="0"/>
    </junction>
    <junction id="267408897" type="priority" x="213617.16" y="452036.04" incLanes="-32978638#0_0 -32978638#0_1 51857518#1_0 51857518#1_1 51857518#1_2" intLanes=":267408897_0_0 :267408897_0_1 :267408897_0_2 :267408897_3_0 :267408897_3_1" shape="213623.59,452034.20 213611.07,452028.88 213609.98,452031.43 213609.57,452032.32 213609.14,452033.19 213608.58,452034.23 213607.82,452035.63 213626.03,452044.28 213626.48,452042.24 213625.94,452040.65 213624.89,452039.28 213623.82,452037.90 213623.22,452036.28">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="267408977" type="priority" x="213147.57" y="451724.12" incLanes="32124744_0 32124744_1 32124744_2 172488482#0_0 172488482#0_1 -32124743_0 -32124743_1 -32124743_2" intLanes=":267408977_0_0 :267408977_0_1 :267408977_2_0 :267408977_3_0 :267408977_3_1" shape="213141.53,451730.37 213155.91,451721.68 213155.37,451720.17 213155.35,451719.37 213155.49,451718.54 213155.80,451717.67 213156.28,451716.77 213151.85,451714.06 213151.30,451714.64 213151.01,451714.73 213150.71,451714.69 213150.40,451714.52 213150.08,451714.21 213137.40,451725.23 213139.06,451727.04 213139.64,451727.68 213140.19,451728.34 213140.79,451729.18">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="11000" foes="11000" cont="0"/>
        <request index="3" response="00000" foes="00100" cont="0"/>
        <request index="4" response="00000" foes="00100" cont="0"/>
    </junction>
    <junction id="267517536" type="dead_end" x="213602.93" y="452310.10" incLanes="-24608844_0 -24608844_1" intLanes="" shape="213602.93,452310.10 213608.10,452310.64 213602.93,452310.10"/>
    <junction id="267517557" type="priority" x="213628.62" y="452137.18" incLanes="32999435_0 32999435_1 32999435_2 32999435_3" intLanes=":267517557_0_0 :267517557_1_0 :267517557_1_1 :267517557_1_2" shape="213626.51,452143.96 213632.97,452134.32 213628.18,452131.25 213622.04,452141.09 213622.70,452141.72 213622.83,452142.07 213622.82,452142.44 213622.68,452142.83 213622.40,452143.24 213623.95,452144.51 213624.77,452143.79 213625.19,452143.63 213625.62,452143.61 213626.06,452143.72">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="267517558" type="priority" x="213619.75" y="452148.09" incLanes="29236658#2_0 24608844_0 24608844_1" intLanes=":267517558_0_0 :267517558_1_0" shape="213626.50,452141.37 213624.95,452140.11 213623.16,452142.16 213622.55,452142.73 213622.12,452142.99 213621.89,452142.95 213621.84,452142.61 213616.66,452142.15 213615.06,452142.95 213625.40,452144.03 213625.55,452142.95 213625.67,452142.58 213625.85,452142.24 213626.11,452141.86">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="267517561" type="priority" x="213494.63" y="452087.44" incLanes="168702040#2_0 168702040#2_1 168702040#2_2 168702040#2_3 24608846#1_0 24608846#1_1" intLanes=":267517561_0_0 :267517561_1_0 :267517561_1_1 :267517561_1_2 :267517561_4_0" shape="213501.44,452095.97 213504.01,452084.66 213490.08,452081.34 213487.25,452092.59 213488.31,452093.31 213488.66,452093.96 213488.90,452094.80 213489.01,452095.85 213489.02,452097.08 213499.41,452097.52 213499.67,452096.46 213499.96,452096.13 213500.35,452095.94 213500.84,452095.89">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01110" foes="01110" cont="0"/>
    </junction>
    <junction id="267782476" type="dead_end" x="213166.75" y="452049.92" incLanes="-37386279_0 -37386279_1" intLanes="" shape="213166.75,452049.92 213167.70,452055.03 213166.75,452049.92"/>
    <junction id="267782478" type="priority" x="213264.50" y="452067.15" incLanes="-24634414#5_0 -24634414#5_1 37386279_0 37386279_1 24634414#4_0 24634414#4_1" intLanes=":267782478_0_0 :267782478_1_0 :267782478_2_0 :267782478_3_0 :267782478_4_0 :267782478_5_0" shape="213270.80,452060.63 213260.53,452059.00 213260.14,452060.06 213259.80,452060.39 213259.38,452060.58 213258.86,452060.65 213258.25,452060.58 213256.19,452070.78 213257.44,452071.26 213257.85,452071.62 213258.10,452072.07 213258.21,452072.60 213258.17,452073.22 213268.41,452075.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="267782484" type="priority" x="213258.41" y="452102.16" incLanes="-24634415_0 -24634415_1 -24634414#4_0 -24634414#4_1" intLanes=":267782484_0_0 :267782484_1_0" shape="213263.46,452107.89 213264.49,452097.54 213254.25,452095.76 213253.97,452099.16 213254.42,452102.00 213255.59,452104.30 213257.49,452106.05 213260.11,452107.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="267782487" type="priority" x="213327.69" y="452109.07" incLanes="24634415_0 24634415_1" intLanes=":267782487_0_0" shape="213327.69,452109.07 213328.21,452103.90 213327.69,452109.07">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="267782490" type="dead_end" x="213399.82" y="452173.63" incLanes="-315358253#1_0 -315358253#1_1" intLanes="" shape="213399.82,452173.63 213405.02,452173.51 213399.82,452173.63"/>
    <junction id="274041341" type="dead_end" x="212893.09" y="451433.20" incLanes="-653473569#5_0 -653473569#5_1" intLanes="" shape="212893.09,451433.20 212891.84,451438.25 212893.09,451433.20"/>
    <junction id="274081675" type="dead_end" x="213001.50" y="451125.40" incLanes="201956810_0 201956810_1" intLanes="" shape="213001.50,451125.40 212997.85,451129.10 213001.50,451125.40"/>
    <junction id="275309964" type="dead_end" x="212917.39" y="451758.97" incLanes="22716549#0_0 22716549#0_1" intLanes="" shape="212917.39,451758.97 212917.68,451764.16 212917.39,451758.97"/>
    <junction id="310446273" type="dead_end" x="213638.08" y="451986.80" incLanes="32978638#0_0 32978638#0_1 32978638#0_2" intLanes="" shape="213638.08,451986.80 213630.35,451983.52 213638.08,451986.80"/>
    <junction id="320006202" type="dead_end" x="212886.36" y="451535.12" incLanes="-104010328_0 -104010328_1" intLanes="" shape="212886.36,451535.12 212886.48,451540.32 212886.36,451535.12"/>
    <junction id="32564121" type="priority" x="213168.51" y="451758.74" incLanes="201089423#2_0 201089423#2_1 201089423#2_2 -32124744_0 -32124744_1 -32124744_2" intLanes=":32564121_0_0 :32564121_0_1 :32564121_2_0 :32564121_2_1" shape="213161.13,451762.77 213176.22,451755.38 213175.97,451754.89 213175.88,451754.72 213175.79,451754.55 213175.67,451754.35 213175.50,451754.07">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="32564122" type="traffic_light" x="213220.84" y="451881.96" incLanes="32999434#0_0 32999434#0_1 32999434#0_2 -201089423#1_0 -201089423#1_1 -201089423#1_2 -24693977#0_0 -24693977#0_1 -24693977#0_2 -24693977#0_3" intLanes=":32564122_0_0 :32564122_1_0 :32564122_1_1 :32564122_3_0 :32564122_3_1 :32564122_9_0 :32564122_6_0 :32564122_6_1 :32564122_8_0" shape="213217.02,451894.56 213232.51,451888.05 213224.39,451868.24 213208.80,451874.50 213208.58,451876.07 213207.93,451877.11 213206.92,451878.32 213205.55,451879.69 213203.82,451881.23 213214.73,451894.01 213215.66,451893.50 213216.06,451893.50 213216.42,451893.68 213216.75,451894.03">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000111" foes="100000111" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="32564123" type="priority" x="213281.60" y="452005.70" incLanes="168702039#1_0 168702039#1_1 168702039#1_2 -32999434#1_0 -32999434#1_1 -32999434#1_2 24634414#5.51_0 24634414#5.51_1 24634414#5.51_2" intLanes=":32564123_0_0 :32564123_1_0 :32564123_1_1 :32564123_3_0 :32564123_3_1 :32564123_11_0 :32564123_6_0 :32564123_6_1 :32564123_8_0 :32564123_8_1 :32564123_8_2" shape="213280.78,452017.90 213294.19,452001.45 213290.41,451998.58 213287.49,451996.58 213285.06,451994.95 213282.76,451993.19 213280.22,451990.79 213277.07,451987.27 213264.22,451998.09 213266.10,452000.52 213267.47,452002.72 213268.33,452004.69 213268.66,452006.43 213268.48,452007.93 213267.78,452009.20 213278.24,452017.89 213279.09,452017.21 213279.51,452017.12 213279.94,452017.21 213280.36,452017.47">
        <request index="0"  response="00000000000" foes="00000100000" cont="0"/>
        <request index="1"  response="00000000000" foes="11111100000" cont="0"/>
        <request index="2"  response="00000000000" foes="11111100000" cont="0"/>
        <request index="3"  response="00000000000" foes="11100000000" cont="0"/>
        <request index="4"  response="00000000000" foes="11100000000" cont="0"/>
        <request index="5"  response="00000000111" foes="11100000111" cont="1"/>
        <request index="6"  response="00000000110" foes="00000000110" cont="0"/>
        <request index="7"  response="00000000110" foes="00000000110" cont="0"/>
        <request index="8"  response="00000111110" foes="00000111110" cont="0"/>
        <request index="9"  response="00000111110" foes="00000111110" cont="0"/>
        <request index="10" response="00000111110" foes="00000111110" cont="0"/>
    </junction>
    <junction id="370357925" type="dead_end" x="213095.72" y="451124.24" incLanes="201956820_0 201956820_1 201956820_2" intLanes="" shape="213092.84,451130.14 213101.22,451129.69 213100.63,451125.33 213099.40,451122.29 213097.52,451120.56 213095.00,451120.14 213091.84,451121.04 213088.04,451123.25" fringe="outer"/>
    <junction id="371774881" type="priority" x="213665.40" y="452155.71" incLanes="266565295#5_0 266565295#5_1 266565295#5_2 51857516#1_0 51857516#1_1 51857516#1_2" intLanes=":371774881_0_0 :371774881_0_1 :371774881_0_2 :371774881_3_0 :371774881_3_1" shape="213659.36,452161.75 213668.87,452147.90 213666.64,452145.84 213666.02,452144.93 213665.42,452144.00 213664.58,452142.99 213663.25,452141.84 213655.47,452146.51 213655.86,452147.56 213655.65,452148.11 213655.26,452148.53 213654.76,452148.71 213654.20,452148.55 213652.00,452160.10 213654.86,452160.36 213655.90,452160.39 213656.89,452160.53 213657.99,452160.93">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="371775491" type="priority" x="213484.54" y="452072.34" incLanes="402600768#1_0 402600768#1_1 402600768#1_2" intLanes=":371775491_0_0 :371775491_0_1" shape="213483.93,452075.49 213485.89,452067.32 213485.56,452067.24 213483.68,452075.43">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="5320786662" type="dead_end" x="213491.66" y="452157.45" incLanes="-24608846#1_0 -24608846#1_1" intLanes="" shape="213491.66,452157.45 213496.86,452157.67 213491.66,452157.45"/>
    <junction id="89129116" type="priority" x="213098.26" y="451297.86" incLanes="201956811#0_0 201956811#0_1" intLanes=":89129116_0_0 :89129116_0_1 :89129116_0_2" shape="213090.01,451290.81 213087.72,451295.87 213087.92,451297.79 213094.73,451308.40 213101.14,451303.54 213104.67,451299.46 213105.32,451296.14 213103.09,451293.59 213097.99,451291.82">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="98101378" type="dead_end" x="213809.54" y="452248.72" incLanes="-266565295#5_0 -266565295#5_1 -266565295#5_2" intLanes="" shape="213809.54,452248.72 213813.57,452241.35 213809.54,452248.72"/>
    <junction id="cluster_1041665560_1641678966" type="priority" x="212975.57" y="451424.61" incLanes="25149219#1_0 25149219#1_1" intLanes=":cluster_1041665560_1641678966_0_0" shape="212978.71,451422.60 212973.65,451421.40 212972.42,451426.63 212977.48,451427.83">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126" type="traffic_light" x="213023.53" y="451299.65" incLanes="10425609#1_0 10425609#1_1 10425609#1_2 10425609#1_3 201956821#1.68_0 201956821#1.68_1 201956821#1.68_2 201956821#1.68_3 124812857#0_0 124812857#0_1 124812857#0_2 124812857#0_3" intLanes=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_0_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_1_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_2_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_3_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4_1 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4_2 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_12_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_8_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_9_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_9_1 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_13_0" shape="213046.08,451310.30 213049.11,451286.89 213048.05,451286.53 213047.73,451286.21 213047.53,451285.79 213047.47,451285.28 213047.54,451284.68 213023.71,451279.72 213022.85,451283.24 213021.86,451286.10 213020.73,451288.32 213019.49,451289.89 213018.11,451290.80 213016.61,451291.06 213016.39,451296.26 213017.37,451297.61 213017.47,451299.26 213017.29,451301.55 213016.86,451304.50 213016.15,451308.08 213041.42,451313.63 213042.32,451311.52 213043.02,451310.84 213043.87,451310.41 213044.89,451310.23">
        <request index="0"  response="000001110000" foes="000001110000" cont="0"/>
        <request index="1"  response="111111110000" foes="111111110000" cont="0"/>
        <request index="2"  response="111011110000" foes="111011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100000000111" cont="0"/>
        <request index="5"  response="000000000000" foes="100000000111" cont="0"/>
        <request index="6"  response="000000000000" foes="100000000111" cont="0"/>
        <request index="7"  response="011100000000" foes="011100000110" cont="1"/>
        <request index="8"  response="000000000000" foes="000010000010" cont="0"/>
        <request index="9"  response="000000000000" foes="000010000110" cont="0"/>
        <request index="10" response="000000000000" foes="000010000110" cont="0"/>
        <request index="11" response="000001111000" foes="000001111110" cont="1"/>
    </junction>
    <junction id="cluster_1526094852_194342371" type="priority" x="212969.58" y="451449.54" incLanes="-164051413_0 -164051413_1 391891458#0_0 391891458#0_1 653473569#5_0 653473569#5_1 653473569#5_2" intLanes=":cluster_1526094852_194342371_0_0 :cluster_1526094852_194342371_1_0 :cluster_1526094852_194342371_2_0 :cluster_1526094852_194342371_3_0 :cluster_1526094852_194342371_3_1" shape="212971.19,451460.41 212974.77,451447.29 212973.82,451446.78 212973.54,451446.40 212973.38,451445.92 212973.36,451445.35 212973.46,451444.70 212968.40,451443.49 212967.96,451444.44 212967.63,451444.71 212967.22,451444.86 212966.74,451444.87 212966.18,451444.74 212962.06,451457.70">
        <request index="0" response="00000" foes="00100" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="0"/>
        <request index="2" response="11001" foes="11001" cont="0"/>
        <request index="3" response="00000" foes="00110" cont="0"/>
        <request index="4" response="00000" foes="00110" cont="0"/>
    </junction>
    <junction id="cluster_1757124350_1757124352" type="traffic_light" x="213067.10" y="451176.18" incLanes="124812856#1_0 124812856#1_1 124812856#1_2 124812856#1_3 -173169611#0_0 -173169611#0_1 201956819#0_0 201956819#0_1 201956819#0_2" intLanes=":cluster_1757124350_1757124352_0_0 :cluster_1757124350_1757124352_0_1 :cluster_1757124350_1757124352_8_0 :cluster_1757124350_1757124352_3_0 :cluster_1757124350_1757124352_4_0 :cluster_1757124350_1757124352_5_0 :cluster_1757124350_1757124352_6_0 :cluster_1757124350_1757124352_6_1" shape="213081.22,451175.71 213061.00,451165.00 213060.25,451165.88 213059.82,451166.08 213059.35,451166.12 213058.84,451166.00 213058.30,451165.73 213053.35,451174.90 213054.23,451175.70 213054.45,451176.16 213054.53,451176.64 213054.45,451177.16 213054.23,451177.71 213073.21,451188.19 213074.51,451185.33 213075.74,451183.35 213076.96,451181.83 213078.23,451180.34 213079.63,451178.44">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11100000" foes="11110000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000100" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="cluster_1833965795_1833965819" type="priority" x="213422.86" y="452063.74" incLanes="168702040#3_0 168702040#3_1 168702040#3_2 168702040#3_3 402600768#0_0 402600768#0_1 402600768#0_2" intLanes=":cluster_1833965795_1833965819_0_0 :cluster_1833965795_1833965819_0_1 :cluster_1833965795_1833965819_0_2 :cluster_1833965795_1833965819_3_0 :cluster_1833965795_1833965819_3_1" shape="213420.35,452075.72 213425.46,452053.46 213419.42,452075.47">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="cluster_274083968_cluster_1200364014_1200364088" type="traffic_light" x="212989.97" y="451459.17" incLanes="201963537#1_0 201963537#1_1 201963537#1_2 201963537#1_3 164051413_0 164051413_1 164051413_2 104010354_0 104010354_1 104010354_2" intLanes=":cluster_274083968_cluster_1200364014_1200364088_0_0 :cluster_274083968_cluster_1200364014_1200364088_0_1 :cluster_274083968_cluster_1200364014_1200364088_8_0 :cluster_274083968_cluster_1200364014_1200364088_3_0 :cluster_274083968_cluster_1200364014_1200364088_4_0 :cluster_274083968_cluster_1200364014_1200364088_5_0 :cluster_274083968_cluster_1200364014_1200364088_6_0 :cluster_274083968_cluster_1200364014_1200364088_6_1" shape="213011.31,451454.28 212985.76,451448.22 212985.30,451449.24 212984.94,451449.55 212984.50,451449.72 212983.98,451449.75 212983.38,451449.64 212979.80,451462.76 212982.32,451463.68 212983.18,451464.20 212983.77,451464.75 212984.10,451465.36 212984.16,451466.00 213008.32,451468.12 213008.70,451465.13 213009.19,451462.96 213009.75,451461.19 213010.32,451459.42 213010.86,451457.26">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11100000" foes="11110000" cont="1"/>
        <request index="3" response="00000000" foes="00000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000100" cont="0"/>
        <request index="6" response="00000000" foes="00010100" cont="0"/>
        <request index="7" response="00000000" foes="00010100" cont="0"/>
    </junction>
    <junction id="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" type="traffic_light" x="213035.92" y="451601.45" incLanes="285716192#0.83_0 285716192#0.83_1 285716192#0.83_2 285716192#0.83_3 285716192#0.83_4 104012170_0 104012170_1 104012170_2 104012170_3 104012170_4 27920078#1_0 27920078#1_1 27920078#1_2 27920078#1_3 27920078#1_4" intLanes=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_0_0 :cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_0_1 :cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_2_0 :cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_2_1 :cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_4_0 :cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_4_1 :cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_6_0 :cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_6_1 :cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_8_0 :cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_8_1 :cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_10_0 :cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_10_1" shape="213047.08,451633.35 213064.64,451618.19 213056.01,451607.38 213046.86,451594.44 213037.84,451580.23 213029.55,451565.60 213022.63,451551.43 213017.71,451538.55 212990.82,451547.30 212991.50,451551.77 212990.81,451556.73 212988.74,451562.20 212985.29,451568.16 212980.47,451574.63 212974.28,451581.59 212984.98,451591.81 212989.62,451587.79 212994.89,451584.51 212999.95,451582.41 213003.98,451581.92 213006.16,451583.49 213005.65,451587.55 213013.47,451590.61 213016.87,451601.69 213017.93,451610.03 213020.99,451610.39 213024.77,451612.16 213029.27,451615.34 213034.49,451619.93 213040.42,451625.94">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="2"  response="000000000000" foes="111111000000" cont="0"/>
        <request index="3"  response="000000000000" foes="111111000000" cont="0"/>
        <request index="4"  response="000000000000" foes="110000000000" cont="0"/>
        <request index="5"  response="000000000000" foes="110000000000" cont="0"/>
        <request index="6"  response="000000001100" foes="110000001100" cont="0"/>
        <request index="7"  response="000000001100" foes="110000001100" cont="0"/>
        <request index="8"  response="000000001100" foes="000000001100" cont="0"/>
        <request index="9"  response="000000001100" foes="000000001100" cont="0"/>
        <request index="10" response="000011111100" foes="000011111100" cont="0"/>
        <request index="11" response="000011111100" foes="000011111100" cont="0"/>
    </junction>
    <junction id="cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468" type="traffic_light" x="213588.57" y="452098.97" incLanes="32124637#1_0 32124637#1_1 32124637#1_2 32124637#1_3 32021112#0_0 32021112#0_1 32021112#0_2 32021112#0_3 51857517#1_0 51857517#1_1 51857517#1_2 51857517#1_3 51857517#1_4" intLanes=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_0_0 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_0_1 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_14_0 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_15_0 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_4_0 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_4_1 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_0 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_1 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_2 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_3 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_10_0 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_10_1 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_12_0 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_12_1" shape="213593.44,452122.47 213607.06,452102.29 213606.42,452101.67 213606.23,452101.30 213606.13,452100.91 213606.13,452100.47 213606.21,452100.01 213579.52,452083.04 213578.49,452084.38 213577.98,452084.81 213577.48,452085.08 213576.98,452085.19 213576.50,452085.14 213567.32,452110.40 213573.11,452112.46 213577.39,452114.01 213580.88,452115.41 213584.25,452117.05 213588.21,452119.27">
        <request index="0"  response="00000000000000" foes="00001111000000" cont="0"/>
        <request index="1"  response="00000000000000" foes="00001111000000" cont="0"/>
        <request index="2"  response="11110000000000" foes="11111111000000" cont="1"/>
        <request index="3"  response="11110000000000" foes="11111111000000" cont="1"/>
        <request index="4"  response="11000000000000" foes="11000000000000" cont="0"/>
        <request index="5"  response="11000000000000" foes="11000000000000" cont="0"/>
        <request index="6"  response="11000100001111" foes="11000100001111" cont="0"/>
        <request index="7"  response="11001000001111" foes="11001000001111" cont="0"/>
        <request index="8"  response="11000000001111" foes="11000001001111" cont="0"/>
        <request index="9"  response="11000000001111" foes="11000010001111" cont="0"/>
        <request index="10" response="00000000000000" foes="00000000001100" cont="0"/>
        <request index="11" response="00000000000000" foes="00000000001100" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111111100" cont="0"/>
        <request index="13" response="00000000000000" foes="00001111111100" cont="0"/>
    </junction>
    <junction id="cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950" type="traffic_light" x="213399.24" y="452062.11" incLanes="168702040#4_0 168702040#4_1 168702040#4_2 168702040#4_3 32999110#0_0 32999110#0_1 32999110#0_2 32999110#0_3 315358253#2_0 315358253#2_1 315358253#2_2" intLanes=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_0_0 :cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_1_0 :cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_1_1 :cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_3_0 :cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_3_1 :cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_9_0 :cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_6_0 :cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_6_1 :cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_8_0" shape="213409.81,452072.88 213415.23,452050.93 213397.79,452045.01 213392.39,452066.75 213393.68,452067.88 213394.00,452068.97 213394.10,452070.42 213393.99,452072.22 213393.66,452074.37 213407.02,452076.89 213407.71,452074.43 213408.14,452073.62 213408.64,452073.09 213409.19,452072.85">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000111" foes="100000111" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="gneJ127" type="priority" x="213517.45" y="452080.24" incLanes="51857517#0_0 51857517#0_1 51857517#0_2" intLanes=":gneJ127_0_0 :gneJ127_0_1 :gneJ127_0_2 :gneJ127_0_3" shape="213519.85,452087.40 213523.29,452073.00 213520.15,452073.11 213517.91,452074.15 213516.57,452074.44 213514.77,452074.25 213512.81,452082.42 213515.57,452083.93 213517.09,452085.89 213518.16,452086.75">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="gneJ136" type="priority" x="213046.77" y="451255.58" incLanes="201956821#0_0 201956821#0_1 201956821#0_2" intLanes=":gneJ136_0_0 :gneJ136_0_1 :gneJ136_0_2" shape="213052.69,451252.75 213044.47,451251.01 213043.45,451253.83 213042.27,451255.67 213041.72,451256.83 213041.25,451258.50 213052.59,451260.91 213052.81,451257.91 213052.48,451255.75 213052.45,451254.46">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="gneJ14" type="priority" x="213272.52" y="452016.64" incLanes="24634414#5_0 24634414#5_1" intLanes=":gneJ14_0_0 :gneJ14_0_1" shape="213273.48,452015.49 213267.01,452010.12 213266.15,452012.42 213266.43,452013.42 213266.85,452014.48 213267.18,452015.73 213267.15,452017.31 213272.28,452018.12 213272.49,452017.05 213272.62,452016.69 213272.81,452016.35 213273.08,452015.97">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="gneJ182" type="dead_end" x="213341.52" y="451638.46" incLanes="-83304175#2_0 -83304175#2_1" intLanes="" shape="213341.52,451638.46 213339.29,451633.76 213341.52,451638.46"/>
    <junction id="gneJ254" type="priority" x="213068.54" y="451635.56" incLanes="285716192#0_0 285716192#0_1 285716192#0_2" intLanes=":gneJ254_0_0 :gneJ254_0_1 :gneJ254_0_2 :gneJ254_0_3" shape="213064.95,451644.09 213071.16,451638.42 213065.98,451632.59 213054.77,451642.26 213056.46,451643.49 213058.14,451643.63 213059.82,451643.21 213061.52,451642.79 213063.22,451642.90">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":249176474_10_0" type="internal" x="213190.80" y="451808.52" incLanes=":249176474_5_0 201089423#0_1 201089423#0_2" intLanes=":249176474_0_0 :249176474_1_0 :249176474_1_1 :249176474_8_0 :249176474_8_1"/>
    <junction id=":32564122_9_0" type="internal" x="213219.33" y="451878.04" incLanes=":32564122_5_0 32999434#0_1 32999434#0_2" intLanes=":32564122_0_0 :32564122_1_0 :32564122_1_1 :32564122_8_0"/>
    <junction id=":32564123_11_0" type="internal" x="213277.28" y="452000.61" incLanes=":32564123_5_0 168702039#1_1 168702039#1_2" intLanes=":32564123_0_0 :32564123_1_0 :32564123_1_1 :32564123_8_0 :32564123_8_1 :32564123_8_2"/>
    <junction id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_12_0" type="internal" x="213029.37" y="451291.09" incLanes=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_7_0 124812857#0_1 124812857#0_2" intLanes=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_1_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_2_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_8_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_9_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_9_1"/>
    <junction id=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_13_0" type="internal" x="213033.55" y="451294.79" incLanes=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_11_0 201956821#1.68_1 201956821#1.68_2 201956821#1.68_3" intLanes=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_1_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_2_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_3_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4_0 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4_1 :cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4_2"/>
    <junction id=":cluster_1757124350_1757124352_8_0" type="internal" x="213064.97" y="451175.41" incLanes=":cluster_1757124350_1757124352_2_0 201956819#0_1 201956819#0_2" intLanes=":cluster_1757124350_1757124352_4_0 :cluster_1757124350_1757124352_5_0 :cluster_1757124350_1757124352_6_0 :cluster_1757124350_1757124352_6_1"/>
    <junction id=":cluster_274083968_cluster_1200364014_1200364088_8_0" type="internal" x="212993.76" y="451460.81" incLanes=":cluster_274083968_cluster_1200364014_1200364088_2_0 104010354_1 104010354_2" intLanes=":cluster_274083968_cluster_1200364014_1200364088_4_0 :cluster_274083968_cluster_1200364014_1200364088_5_0 :cluster_274083968_cluster_1200364014_1200364088_6_0 :cluster_274083968_cluster_1200364014_1200364088_6_1"/>
    <junction id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_14_0" type="internal" x="213584.90" y="452102.08" incLanes=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_2_0 51857517#1_1 51857517#1_2 51857517#1_3 51857517#1_4" intLanes=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_0 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_1 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_2 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_3 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_10_0 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_10_1 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_12_0 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_12_1"/>
    <junction id=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_15_0" type="internal" x="213585.93" y="452102.28" incLanes=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_2_1 51857517#1_1 51857517#1_2 51857517#1_3 51857517#1_4" intLanes=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_0 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_1 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_2 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_3 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_10_0 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_10_1 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_12_0 :cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_12_1"/>
    <junction id=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_9_0" type="internal" x="213402.01" y="452059.87" incLanes=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_5_0 168702040#4_1 168702040#4_2 168702040#4_3" intLanes=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_0_0 :cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_1_0 :cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_1_1 :cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_8_0"/>

    <connection from="-164051413" to="-653473569#5" fromLane="1" toLane="1" via=":cluster_1526094852_194342371_0_0" dir="s" state="M"/>
    <connection from="-173169611#0" to="201956820" fromLane="1" toLane="1" via=":cluster_1757124350_1757124352_3_0" tl="cluster_1757124350_1757124352" linkIndex="3" dir="r" state="o"/>
    <connection from="-173169611#0" to="201956821#0" fromLane="1" toLane="2" via=":cluster_1757124350_1757124352_4_0" tl="cluster_1757124350_1757124352" linkIndex="4" dir="l" state="o"/>
    <connection from="-201089423#1" to="-32999434#1" fromLane="1" toLane="1" via=":32564122_3_0" tl="32564122" linkIndex="3" dir="s" state="O"/>
    <connection from="-201089423#1" to="-32999434#1" fromLane="2" toLane="2" via=":32564122_3_1" tl="32564122" linkIndex="4" dir="s" state="O"/>
    <connection from="-201089423#1" to="24693977#0" fromLane="2" toLane="1" via=":32564122_5_0" tl="32564122" linkIndex="5" dir="l" state="o"/>
    <connection from="-201089423#2" to="-201089423#1" fromLane="1" toLane="1" via=":249176474_3_0" dir="s" state="M"/>
    <connection from="-201089423#2" to="-201089423#1" fromLane="2" toLane="2" via=":249176474_3_1" dir="s" state="M"/>
    <connection from="-201089423#2" to="22716549#0" fromLane="2" toLane="1" via=":249176474_5_0" dir="l" state="m"/>
    <connection from="-22716549#6" to="201089423#2" fromLane="1" toLane="1" via=":249176474_6_0" dir="r" state="m"/>
    <connection from="-22716549#6" to="201089423#2" fromLane="1" toLane="2" via=":249176474_6_1" dir="r" state="m"/>
    <connection from="-22716549#6" to="-201089423#1" fromLane="1" toLane="1" via=":249176474_8_0" dir="l" state="m"/>
    <connection from="-22716549#6" to="-201089423#1" fromLane="1" toLane="2" via=":249176474_8_1" dir="l" state="m"/>
    <connection from="-24634414#4" to="24634415" fromLane="1" toLane="1" via=":267782484_1_0" dir="r" state="M"/>
    <connection from="-24634414#5" to="-24634414#4" fromLane="1" toLane="1" via=":267782478_0_0" dir="s" state="m"/>
    <connection from="-24634414#5" to="-37386279" fromLane="1" toLane="1" via=":267782478_1_0" dir="l" state="m"/>
    <connection from="-24634415" to="24634414#4" fromLane="1" toLane="1" via=":267782484_0_0" dir="l" state="M"/>
    <connection from="-24693977#0" to="201089423#0" fromLane="1" toLane="1" via=":32564122_6_0" tl="32564122" linkIndex="6" dir="r" state="o"/>
    <connection from="-24693977#0" to="201089423#0" fromLane="2" toLane="2" via=":32564122_6_1" tl="32564122" linkIndex="7" dir="r" state="o"/>
    <connection from="-24693977#0" to="-32999434#1" fromLane="3" toLane="2" via=":32564122_8_0" tl="32564122" linkIndex="8" dir="l" state="o"/>
    <connection from="-24693977#1" to="-24693977#0" fromLane="1" toLane="1" via=":247957651_1_0" dir="s" state="M"/>
    <connection from="-24693977#1" to="-24693977#0" fromLane="2" toLane="2" via=":247957651_1_1" dir="s" state="M"/>
    <connection from="-24693977#1" to="-24693977#0" fromLane="3" toLane="3" via=":247957651_1_2" dir="s" state="M"/>
    <connection from="-315358253#2" to="-315358253#1" fromLane="1" toLane="1" via=":1205464844_0_0" dir="s" state="M"/>
    <connection from="-32124743" to="-32124744" fromLane="1" toLane="1" via=":267408977_3_0" dir="s" state="M"/>
    <connection from="-32124743" to="-32124744" fromLane="2" toLane="2" via=":267408977_3_1" dir="s" state="M"/>
    <connection from="-32124744" to="-201089423#2" fromLane="1" toLane="1" via=":32564121_2_0" dir="s" state="M"/>
    <connection from="-32124744" to="-201089423#2" fromLane="2" toLane="2" via=":32564121_2_1" dir="s" state="M"/>
    <connection from="-32124745" to="172488483#0" fromLane="1" toLane="1" via=":1833941883_2_0" dir="R" state="M"/>
    <connection from="-32124745" to="-32124743" fromLane="1" toLane="1" via=":1833941883_3_0" dir="s" state="M"/>
    <connection from="-32124745" to="-32124743" fromLane="2" toLane="2" via=":1833941883_3_1" dir="s" state="M"/>
    <connection from="-32978638#0" to="32021112#0" fromLane="1" toLane="1" via=":267408897_0_0" dir="s" state="M"/>
    <connection from="-32978638#0" to="32021112#0" fromLane="1" toLane="2" via=":267408897_0_1" dir="s" state="M"/>
    <connection from="-32978638#0" to="32021112#0" fromLane="1" toLane="3" via=":267408897_0_2" dir="s" state="M"/>
    <connection from="-32999434#1" to="32999110#0" fromLane="1" toLane="1" via=":32564123_3_0" dir="s" state="M"/>
    <connection from="-32999434#1" to="32999110#0" fromLane="2" toLane="2" via=":32564123_3_1" dir="s" state="M"/>
    <connection from="-32999434#1" to="-24634414#5" fromLane="2" toLane="1" via=":32564123_5_0" dir="l" state="m"/>
    <connection from="104010354" to="-164051413" fromLane="1" toLane="1" via=":cluster_274083968_cluster_1200364014_1200364088_5_0" tl="gneJ207" linkIndex="5" dir="r" state="O"/>
    <connection from="104010354" to="124812857#0" fromLane="1" toLane="2" via=":cluster_274083968_cluster_1200364014_1200364088_6_0" tl="gneJ207" linkIndex="6" dir="s" state="O"/>
    <connection from="104010354" to="124812857#0" fromLane="2" toLane="3" via=":cluster_274083968_cluster_1200364014_1200364088_6_1" tl="gneJ207" linkIndex="7" dir="s" state="O"/>
    <connection from="104010439#1" to="202070434#0" fromLane="1" toLane="1" via=":1200363932_0_0" dir="s" state="M"/>
    <connection from="104010439#1" to="202070434#0" fromLane="2" toLane="2" via=":1200363932_0_1" dir="s" state="M"/>
    <connection from="104010460#1" to="202070434#0" fromLane="1" toLane="1" via=":1200363932_2_0" dir="s" state="m"/>
    <connection from="104010460#1" to="202070434#0" fromLane="2" toLane="2" via=":1200363932_2_1" dir="s" state="m"/>
    <connection from="104010475#0" to="104012170" fromLane="1" toLane="1" via=":1200363973_0_0" dir="s" state="M"/>
    <connection from="104010475#0" to="104012170" fromLane="2" toLane="2" via=":1200363973_0_1" dir="s" state="M"/>
    <connection from="104010475#0" to="104012170" fromLane="2" toLane="3" via=":1200363973_0_2" dir="s" state="M"/>
    <connection from="104010475#0" to="104012170" fromLane="2" toLane="4" via=":1200363973_0_3" dir="s" state="M"/>
    <connection from="104012170" to="-32124745" fromLane="1" toLane="1" via=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_4_0" tl="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" linkIndex="4" dir="s" state="O"/>
    <connection from="104012170" to="-32124745" fromLane="2" toLane="2" via=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_4_1" tl="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" linkIndex="5" dir="s" state="O"/>
    <connection from="104012170" to="104010460#1" fromLane="3" toLane="1" via=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_6_0" tl="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" linkIndex="6" dir="s" state="o"/>
    <connection from="104012170" to="104010460#1" fromLane="4" toLane="2" via=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_6_1" tl="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" linkIndex="7" dir="s" state="o"/>
    <connection from="10425609#0" to="10425609#1" fromLane="1" toLane="1" via=":1195228772_0_0" dir="s" state="M"/>
    <connection from="10425609#0" to="10425609#1" fromLane="2" toLane="2" via=":1195228772_0_1" dir="s" state="M"/>
    <connection from="10425609#0" to="10425609#1" fromLane="3" toLane="3" via=":1195228772_0_2" dir="s" state="M"/>
    <connection from="10425609#1" to="201963537#1" fromLane="1" toLane="1" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_0_0" tl="gneJ143" linkIndex="0" dir="r" state="o"/>
    <connection from="10425609#1" to="25149219#1" fromLane="2" toLane="1" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_1_0" tl="gneJ143" linkIndex="1" dir="s" state="o"/>
    <connection from="10425609#1" to="201956819#0" fromLane="3" toLane="2" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_2_0" tl="gneJ143" linkIndex="2" dir="l" state="o"/>
    <connection from="118362731" to="202070434#2" fromLane="1" toLane="1" via=":1331204963_2_0" dir="s" state="m"/>
    <connection from="118362731" to="202070434#2" fromLane="1" toLane="2" via=":1331204963_2_1" dir="s" state="m"/>
    <connection from="124812856#0" to="124812856#1" fromLane="1" toLane="1" via=":1387938626_0_0" dir="s" state="M"/>
    <connection from="124812856#0" to="124812856#1" fromLane="2" toLane="2" via=":1387938626_0_1" dir="s" state="M"/>
    <connection from="124812856#0" to="124812856#1" fromLane="2" toLane="3" via=":1387938626_0_2" dir="s" state="M"/>
    <connection from="124812856#1" to="201956821#0" fromLane="1" toLane="1" via=":cluster_1757124350_1757124352_0_0" tl="cluster_1757124350_1757124352" linkIndex="0" dir="s" state="O"/>
    <connection from="124812856#1" to="201956821#0" fromLane="2" toLane="2" via=":cluster_1757124350_1757124352_0_1" tl="cluster_1757124350_1757124352" linkIndex="1" dir="s" state="O"/>
    <connection from="124812856#1" to="201956810" fromLane="3" toLane="1" via=":cluster_1757124350_1757124352_2_0" tl="cluster_1757124350_1757124352" linkIndex="2" dir="l" state="o"/>
    <connection from="124812857#0" to="25149219#1" fromLane="1" toLane="1" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_8_0" tl="gneJ143" linkIndex="8" dir="r" state="O"/>
    <connection from="124812857#0" to="201956819#0" fromLane="1" toLane="1" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_9_0" tl="gneJ143" linkIndex="9" dir="s" state="O"/>
    <connection from="124812857#0" to="201956819#0" fromLane="2" toLane="2" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_9_1" tl="gneJ143" linkIndex="10" dir="s" state="O"/>
    <connection from="124812857#0" to="201956811#0" fromLane="3" toLane="1" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_11_0" tl="gneJ143" linkIndex="11" dir="l" state="o"/>
    <connection from="164051413" to="124812857#0" fromLane="1" toLane="1" via=":cluster_274083968_cluster_1200364014_1200364088_3_0" tl="gneJ207" linkIndex="3" dir="r" state="O"/>
    <connection from="164051413" to="104010475#0" fromLane="2" toLane="2" via=":cluster_274083968_cluster_1200364014_1200364088_4_0" tl="gneJ207" linkIndex="4" dir="l" state="o"/>
    <connection from="168702039#1" to="-24634414#5" fromLane="1" toLane="1" via=":32564123_0_0" dir="r" state="M"/>
    <connection from="168702039#1" to="32999434#0" fromLane="1" toLane="1" via=":32564123_1_0" dir="s" state="M"/>
    <connection from="168702039#1" to="32999434#0" fromLane="2" toLane="2" via=":32564123_1_1" dir="s" state="M"/>
    <connection from="168702040#1" to="168702040#2" fromLane="1" toLane="1" via=":2001713465_0_0" dir="s" state="M"/>
    <connection from="168702040#1" to="168702040#2" fromLane="1" toLane="2" via=":2001713465_0_1" dir="s" state="M"/>
    <connection from="168702040#1" to="168702040#2" fromLane="2" toLane="3" via=":2001713465_0_2" dir="s" state="M"/>
    <connection from="168702040#2" to="-24608846#1" fromLane="1" toLane="1" via=":267517561_0_0" dir="r" state="M"/>
    <connection from="168702040#2" to="168702040#3" fromLane="1" toLane="1" via=":267517561_1_0" dir="s" state="M"/>
    <connection from="168702040#2" to="168702040#3" fromLane="2" toLane="2" via=":267517561_1_1" dir="s" state="M"/>
    <connection from="168702040#2" to="168702040#3" fromLane="3" toLane="3" via=":267517561_1_2" dir="s" state="M"/>
    <connection from="168702040#3" to="168702040#4" fromLane="1" toLane="1" via=":cluster_1833965795_1833965819_0_0" dir="s" state="M"/>
    <connection from="168702040#3" to="168702040#4" fromLane="2" toLane="2" via=":cluster_1833965795_1833965819_0_1" dir="s" state="M"/>
    <connection from="168702040#3" to="168702040#4" fromLane="3" toLane="3" via=":cluster_1833965795_1833965819_0_2" dir="s" state="M"/>
    <connection from="168702040#4" to="-315358253#2" fromLane="1" toLane="1" via=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_0_0" tl="gneJ260" linkIndex="0" dir="r" state="O"/>
    <connection from="168702040#4" to="168702039#1" fromLane="2" toLane="1" via=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_1_0" tl="gneJ260" linkIndex="1" dir="s" state="O"/>
    <connection from="168702040#4" to="168702039#1" fromLane="3" toLane="2" via=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_1_1" tl="gneJ260" linkIndex="2" dir="s" state="O"/>
    <connection from="172488482#0" to="-32124744" fromLane="1" toLane="1" via=":267408977_2_0" dir="r" state="m"/>
    <connection from="172488483#0" to="-83304175#2" fromLane="1" toLane="1" via=":1833941877_1_0" dir="s" state="="/>
    <connection from="201089423#0" to="22716549#0" fromLane="1" toLane="1" via=":249176474_0_0" dir="r" state="M"/>
    <connection from="201089423#0" to="201089423#2" fromLane="1" toLane="1" via=":249176474_1_0" dir="s" state="M"/>
    <connection from="201089423#0" to="201089423#2" fromLane="2" toLane="2" via=":249176474_1_1" dir="s" state="M"/>
    <connection from="201089423#2" to="32124744" fromLane="1" toLane="1" via=":32564121_0_0" dir="s" state="M"/>
    <connection from="201089423#2" to="32124744" fromLane="2" toLane="2" via=":32564121_0_1" dir="s" state="M"/>
    <connection from="201956811#0" to="10425609#0" fromLane="1" toLane="1" via=":89129116_0_0" dir="l" state="M"/>
    <connection from="201956811#0" to="10425609#0" fromLane="1" toLane="2" via=":89129116_0_1" dir="l" state="M"/>
    <connection from="201956811#0" to="10425609#0" fromLane="1" toLane="3" via=":89129116_0_2" dir="l" state="M"/>
    <connection from="201956819#0" to="201956810" fromLane="1" toLane="1" via=":cluster_1757124350_1757124352_5_0" tl="cluster_1757124350_1757124352" linkIndex="5" dir="r" state="O"/>
    <connection from="201956819#0" to="201956820" fromLane="1" toLane="1" via=":cluster_1757124350_1757124352_6_0" tl="cluster_1757124350_1757124352" linkIndex="6" dir="s" state="O"/>
    <connection from="201956819#0" to="201956820" fromLane="2" toLane="2" via=":cluster_1757124350_1757124352_6_1" tl="cluster_1757124350_1757124352" linkIndex="7" dir="s" state="O"/>
    <connection from="201956821#0" to="201956821#1.68" fromLane="1" toLane="1" via=":gneJ136_0_0" dir="s" state="M"/>
    <connection from="201956821#0" to="201956821#1.68" fromLane="1" toLane="2" via=":gneJ136_0_1" dir="s" state="M"/>
    <connection from="201956821#0" to="201956821#1.68" fromLane="2" toLane="3" via=":gneJ136_0_2" dir="s" state="M"/>
    <connection from="201956821#1.68" to="201956811#0" fromLane="1" toLane="1" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_3_0" tl="gneJ143" linkIndex="3" dir="r" state="O"/>
    <connection from="201956821#1.68" to="201963537#1" fromLane="1" toLane="1" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4_0" tl="gneJ143" linkIndex="4" dir="s" state="O"/>
    <connection from="201956821#1.68" to="201963537#1" fromLane="2" toLane="2" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4_1" tl="gneJ143" linkIndex="5" dir="s" state="O"/>
    <connection from="201956821#1.68" to="201963537#1" fromLane="3" toLane="3" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4_2" tl="gneJ143" linkIndex="6" dir="s" state="O"/>
    <connection from="201956821#1.68" to="25149219#1" fromLane="3" toLane="1" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_7_0" tl="gneJ143" linkIndex="7" dir="l" state="o"/>
    <connection from="201963535" to="-104010328" fromLane="1" toLane="1" via=":1200363969_0_0" dir="r" state="M"/>
    <connection from="201963535" to="104010354" fromLane="1" toLane="1" via=":1200363969_1_0" dir="s" state="M"/>
    <connection from="201963535" to="104010354" fromLane="2" toLane="2" via=":1200363969_1_1" dir="s" state="M"/>
    <connection from="201963537#1" to="104010475#0" fromLane="1" toLane="1" via=":cluster_274083968_cluster_1200364014_1200364088_0_0" tl="gneJ207" linkIndex="0" dir="s" state="O"/>
    <connection from="201963537#1" to="104010475#0" fromLane="2" toLane="2" via=":cluster_274083968_cluster_1200364014_1200364088_0_1" tl="gneJ207" linkIndex="1" dir="s" state="O"/>
    <connection from="201963537#1" to="-164051413" fromLane="3" toLane="1" via=":cluster_274083968_cluster_1200364014_1200364088_2_0" tl="gneJ207" linkIndex="2" dir="l" state="o"/>
    <connection from="202070434#0" to="202070434#2" fromLane="1" toLane="1" via=":1331204963_0_0" dir="s" state="M"/>
    <connection from="202070434#0" to="202070434#2" fromLane="2" toLane="2" via=":1331204963_0_1" dir="s" state="M"/>
    <connection from="202070434#2" to="27920078#0" fromLane="1" toLane="1" via=":1526094877_0_0" dir="l" state="M"/>
    <connection from="202070434#2" to="27920078#0" fromLane="2" toLane="2" via=":1526094877_0_1" dir="l" state="M"/>
    <connection from="202070434#2" to="27920078#0" fromLane="2" toLane="3" via=":1526094877_0_2" dir="l" state="M"/>
    <connection from="202070434#2" to="27920078#0" fromLane="2" toLane="4" via=":1526094877_0_3" dir="l" state="M"/>
    <connection from="24599188#0.94" to="172488482#0" fromLane="1" toLane="1" via=":1833941877_0_0" dir="s" state="="/>
    <connection from="24608844" to="32124634" fromLane="1" toLane="1" via=":267517558_1_0" dir="s" state="M"/>
    <connection from="24608846#1" to="168702040#3" fromLane="1" toLane="1" via=":267517561_4_0" dir="r" state="m"/>
    <connection from="24634414#4" to="-37386279" fromLane="1" toLane="1" via=":267782478_4_0" dir="r" state="M"/>
    <connection from="24634414#4" to="24634414#5" fromLane="1" toLane="1" via=":267782478_5_0" dir="s" state="m"/>
    <connection from="24634414#5" to="24634414#5.51" fromLane="1" toLane="1" via=":gneJ14_0_0" dir="s" state="M"/>
    <connection from="24634414#5" to="24634414#5.51" fromLane="1" toLane="2" via=":gneJ14_0_1" dir="s" state="M"/>
    <connection from="24634414#5.51" to="32999434#0" fromLane="1" toLane="1" via=":32564123_6_0" dir="r" state="m"/>
    <connection from="24634414#5.51" to="32999434#0" fromLane="1" toLane="2" via=":32564123_6_1" dir="r" state="m"/>
    <connection from="24634414#5.51" to="32999110#0" fromLane="2" toLane="1" via=":32564123_8_0" dir="l" state="m"/>
    <connection from="24634414#5.51" to="32999110#0" fromLane="2" toLane="2" via=":32564123_8_1" dir="l" state="m"/>
    <connection from="24634414#5.51" to="32999110#0" fromLane="2" toLane="3" via=":32564123_8_2" dir="l" state="m"/>
    <connection from="24634415" to="-24634415" fromLane="1" toLane="1" via=":267782487_0_0" dir="t" state="M"/>
    <connection from="24693977#0" to="24693977#1" fromLane="1" toLane="1" via=":247957651_0_0" dir="s" state="M"/>
    <connection from="25145012#7" to="104010354" fromLane="1" toLane="1" via=":1200363969_3_0" dir="r" state="m"/>
    <connection from="25149219#1" to="391891458#0" fromLane="1" toLane="1" via=":cluster_1041665560_1641678966_0_0" dir="s" state="M"/>
    <connection from="266565295#5" to="32999435" fromLane="1" toLane="1" via=":371774881_0_0" dir="s" state="M"/>
    <connection from="266565295#5" to="32999435" fromLane="2" toLane="2" via=":371774881_0_1" dir="s" state="M"/>
    <connection from="266565295#5" to="32999435" fromLane="2" toLane="3" via=":371774881_0_2" dir="s" state="M"/>
    <connection from="27920078#0" to="27920078#1" fromLane="1" toLane="1" via=":1331204959_0_0" dir="s" state="M"/>
    <connection from="27920078#0" to="27920078#1" fromLane="2" toLane="2" via=":1331204959_0_1" dir="s" state="M"/>
    <connection from="27920078#0" to="27920078#1" fromLane="3" toLane="3" via=":1331204959_0_2" dir="s" state="M"/>
    <connection from="27920078#0" to="27920078#1" fromLane="4" toLane="4" via=":1331204959_0_3" dir="s" state="M"/>
    <connection from="27920078#0" to="118362731" fromLane="4" toLane="1" via=":1331204959_4_0" dir="L" state="M"/>
    <connection from="27920078#1" to="201963535" fromLane="1" toLane="1" via=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_8_0" tl="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" linkIndex="8" dir="r" state="o"/>
    <connection from="27920078#1" to="201963535" fromLane="2" toLane="2" via=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_8_1" tl="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" linkIndex="9" dir="r" state="o"/>
    <connection from="27920078#1" to="-32124745" fromLane="3" toLane="1" via=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_10_0" tl="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" linkIndex="10" dir="l" state="o"/>
    <connection from="27920078#1" to="-32124745" fromLane="4" toLane="2" via=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_10_1" tl="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" linkIndex="11" dir="l" state="o"/>
    <connection from="285716192#0" to="285716192#0.83" fromLane="1" toLane="1" via=":gneJ254_0_0" dir="s" state="M"/>
    <connection from="285716192#0" to="285716192#0.83" fromLane="1" toLane="2" via=":gneJ254_0_1" dir="s" state="M"/>
    <connection from="285716192#0" to="285716192#0.83" fromLane="1" toLane="3" via=":gneJ254_0_2" dir="s" state="M"/>
    <connection from="285716192#0" to="285716192#0.83" fromLane="2" toLane="4" via=":gneJ254_0_3" dir="s" state="M"/>
    <connection from="285716192#0.83" to="104010439#1" fromLane="1" toLane="1" via=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_0_0" tl="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" linkIndex="0" dir="r" state="O"/>
    <connection from="285716192#0.83" to="104010439#1" fromLane="2" toLane="2" via=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_0_1" tl="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" linkIndex="1" dir="r" state="O"/>
    <connection from="285716192#0.83" to="201963535" fromLane="3" toLane="1" via=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_2_0" tl="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" linkIndex="2" dir="s" state="O"/>
    <connection from="285716192#0.83" to="201963535" fromLane="4" toLane="2" via=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_2_1" tl="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" linkIndex="3" dir="s" state="O"/>
    <connection from="29236658#2" to="-24608844" fromLane="0" toLane="1" via=":267517558_0_0" dir="s" state="M"/>
    <connection from="315358253#1" to="315358253#2" fromLane="1" toLane="1" via=":1205464844_1_0" dir="s" state="M"/>
    <connection from="315358253#1" to="315358253#2" fromLane="1" toLane="2" via=":1205464844_1_1" dir="s" state="M"/>
    <connection from="315358253#2" to="168702039#1" fromLane="1" toLane="1" via=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_6_0" tl="gneJ260" linkIndex="6" dir="r" state="o"/>
    <connection from="315358253#2" to="168702039#1" fromLane="2" toLane="2" via=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_6_1" tl="gneJ260" linkIndex="7" dir="r" state="o"/>
    <connection from="315358253#2" to="402600768#0" fromLane="2" toLane="2" via=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_8_0" tl="gneJ260" linkIndex="8" dir="l" state="o"/>
    <connection from="32021112#0" to="51857516#1" fromLane="1" toLane="1" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_4_0" tl="gneJ210" linkIndex="4" dir="r" state="o"/>
    <connection from="32021112#0" to="51857516#1" fromLane="1" toLane="2" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_4_1" tl="gneJ210" linkIndex="5" dir="r" state="o"/>
    <connection from="32021112#0" to="168702040#1" fromLane="2" toLane="1" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_0" tl="gneJ210" linkIndex="6" dir="l" state="o"/>
    <connection from="32021112#0" to="168702040#1" fromLane="2" toLane="2" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_1" tl="gneJ210" linkIndex="7" dir="l" state="o"/>
    <connection from="32021112#0" to="168702040#1" fromLane="3" toLane="1" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_2" tl="gneJ210" linkIndex="8" dir="l" state="o"/>
    <connection from="32021112#0" to="168702040#1" fromLane="3" toLane="2" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6_3" tl="gneJ210" linkIndex="9" dir="l" state="o"/>
    <connection from="32124634" to="32124637#1" fromLane="1" toLane="1" via=":1636343531_3_0" dir="r" state="m"/>
    <connection from="32124634" to="32124637#1" fromLane="1" toLane="2" via=":1636343531_3_1" dir="r" state="m"/>
    <connection from="32124634" to="32124637#1" fromLane="1" toLane="3" via=":1636343531_3_2" dir="r" state="m"/>
    <connection from="32124637#0" to="32124637#1" fromLane="1" toLane="1" via=":1636343531_0_0" dir="s" state="M"/>
    <connection from="32124637#0" to="32124637#1" fromLane="2" toLane="2" via=":1636343531_0_1" dir="s" state="M"/>
    <connection from="32124637#0" to="32124637#1" fromLane="3" toLane="3" via=":1636343531_0_2" dir="s" state="M"/>
    <connection from="32124637#1" to="168702040#1" fromLane="1" toLane="1" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_0_0" tl="gneJ210" linkIndex="0" dir="s" state="O"/>
    <connection from="32124637#1" to="168702040#1" fromLane="2" toLane="2" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_0_1" tl="gneJ210" linkIndex="1" dir="s" state="O"/>
    <connection from="32124637#1" to="51857518#1" fromLane="3" toLane="1" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_2_0" tl="gneJ210" linkIndex="2" dir="l" state="o"/>
    <connection from="32124637#1" to="51857518#1" fromLane="3" toLane="2" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_2_1" tl="gneJ210" linkIndex="3" dir="l" state="o"/>
    <connection from="32124743" to="285716192#0" fromLane="1" toLane="1" via=":1833941883_0_0" dir="s" state="M"/>
    <connection from="32124743" to="285716192#0" fromLane="2" toLane="2" via=":1833941883_0_1" dir="s" state="M"/>
    <connection from="32124744" to="32124743" fromLane="1" toLane="1" via=":267408977_0_0" dir="s" state="M"/>
    <connection from="32124744" to="32124743" fromLane="2" toLane="2" via=":267408977_0_1" dir="s" state="M"/>
    <connection from="32999110#0" to="402600768#0" fromLane="1" toLane="1" via=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_3_0" tl="gneJ260" linkIndex="3" dir="s" state="O"/>
    <connection from="32999110#0" to="402600768#0" fromLane="2" toLane="2" via=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_3_1" tl="gneJ260" linkIndex="4" dir="s" state="O"/>
    <connection from="32999110#0" to="-315358253#2" fromLane="3" toLane="1" via=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_5_0" tl="gneJ260" linkIndex="5" dir="l" state="o"/>
    <connection from="32999434#0" to="24693977#0" fromLane="1" toLane="1" via=":32564122_0_0" tl="32564122" linkIndex="0" dir="r" state="O"/>
    <connection from="32999434#0" to="201089423#0" fromLane="1" toLane="1" via=":32564122_1_0" tl="32564122" linkIndex="1" dir="s" state="O"/>
    <connection from="32999434#0" to="201089423#0" fromLane="2" toLane="2" via=":32564122_1_1" tl="32564122" linkIndex="2" dir="s" state="O"/>
    <connection from="32999435" to="29236658#2" fromLane="1" toLane="0" via=":267517557_0_0" dir="r" state="M"/>
    <connection from="32999435" to="32124637#0" fromLane="1" toLane="1" via=":267517557_1_0" dir="s" state="M"/>
    <connection from="32999435" to="32124637#0" fromLane="2" toLane="2" via=":267517557_1_1" dir="s" state="M"/>
    <connection from="32999435" to="32124637#0" fromLane="3" toLane="3" via=":267517557_1_2" dir="s" state="M"/>
    <connection from="37386279" to="24634414#5" fromLane="1" toLane="1" via=":267782478_2_0" dir="r" state="M"/>
    <connection from="37386279" to="-24634414#4" fromLane="1" toLane="1" via=":267782478_3_0" dir="l" state="M"/>
    <connection from="391891458#0" to="164051413" fromLane="1" toLane="1" via=":cluster_1526094852_194342371_1_0" dir="r" state="m"/>
    <connection from="391891458#0" to="-653473569#5" fromLane="1" toLane="1" via=":cluster_1526094852_194342371_2_0" dir="l" state="m"/>
    <connection from="402600768#0" to="402600768#1" fromLane="1" toLane="1" via=":cluster_1833965795_1833965819_3_0" dir="s" state="M"/>
    <connection from="402600768#0" to="402600768#1" fromLane="2" toLane="2" via=":cluster_1833965795_1833965819_3_1" dir="s" state="M"/>
    <connection from="402600768#1" to="51857517#0" fromLane="1" toLane="1" via=":371775491_0_0" dir="s" state="M"/>
    <connection from="402600768#1" to="51857517#0" fromLane="2" toLane="2" via=":371775491_0_1" dir="s" state="M"/>
    <connection from="51857516#1" to="-266565295#5" fromLane="1" toLane="1" via=":371774881_3_0" dir="s" state="M"/>
    <connection from="51857516#1" to="-266565295#5" fromLane="2" toLane="2" via=":371774881_3_1" dir="s" state="M"/>
    <connection from="51857517#0" to="51857517#0.33" fromLane="1" toLane="1" via=":gneJ127_0_0" dir="s" state="M"/>
    <connection from="51857517#0" to="51857517#0.33" fromLane="1" toLane="2" via=":gneJ127_0_1" dir="s" state="M"/>
    <connection from="51857517#0" to="51857517#0.33" fromLane="1" toLane="3" via=":gneJ127_0_2" dir="s" state="M"/>
    <connection from="51857517#0" to="51857517#0.33" fromLane="2" toLane="4" via=":gneJ127_0_3" dir="s" state="M"/>
    <connection from="51857517#0.33" to="51857517#1" fromLane="1" toLane="1" via=":1833965838_0_0" dir="s" state="M"/>
    <connection from="51857517#0.33" to="51857517#1" fromLane="2" toLane="2" via=":1833965838_0_1" dir="s" state="M"/>
    <connection from="51857517#0.33" to="51857517#1" fromLane="3" toLane="3" via=":1833965838_0_2" dir="s" state="M"/>
    <connection from="51857517#0.33" to="51857517#1" fromLane="4" toLane="4" via=":1833965838_0_3" dir="s" state="M"/>
    <connection from="51857517#1" to="51857518#1" fromLane="1" toLane="1" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_10_0" tl="gneJ210" linkIndex="10" dir="r" state="O"/>
    <connection from="51857517#1" to="51857518#1" fromLane="2" toLane="2" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_10_1" tl="gneJ210" linkIndex="11" dir="r" state="O"/>
    <connection from="51857517#1" to="51857516#1" fromLane="3" toLane="1" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_12_0" tl="gneJ210" linkIndex="12" dir="s" state="O"/>
    <connection from="51857517#1" to="51857516#1" fromLane="4" toLane="2" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_12_1" tl="gneJ210" linkIndex="13" dir="s" state="O"/>
    <connection from="51857518#1" to="32978638#0" fromLane="1" toLane="1" via=":267408897_3_0" dir="s" state="M"/>
    <connection from="51857518#1" to="32978638#0" fromLane="2" toLane="2" via=":267408897_3_1" dir="s" state="M"/>
    <connection from="653473569#5" to="164051413" fromLane="1" toLane="1" via=":cluster_1526094852_194342371_3_0" dir="s" state="M"/>
    <connection from="653473569#5" to="164051413" fromLane="2" toLane="2" via=":cluster_1526094852_194342371_3_1" dir="s" state="M"/>

    <connection from=":1195228772_0" to="10425609#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1195228772_0" to="10425609#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1195228772_0" to="10425609#1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1200363932_0" to="202070434#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1200363932_0" to="202070434#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1200363932_2" to="202070434#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1200363932_2" to="202070434#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1200363969_0" to="-104010328" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1200363969_1" to="104010354" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1200363969_1" to="104010354" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1200363969_3" to="104010354" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1200363973_0" to="104012170" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1200363973_0" to="104012170" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1200363973_0" to="104012170" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1200363973_0" to="104012170" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":1205464844_0" to="-315358253#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1205464844_1" to="315358253#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1205464844_1" to="315358253#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1331204959_0" to="27920078#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1331204959_0" to="27920078#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1331204959_0" to="27920078#1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1331204959_0" to="27920078#1" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":1331204959_4" to="118362731" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":1331204963_0" to="202070434#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1331204963_0" to="202070434#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1331204963_2" to="202070434#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1331204963_2" to="202070434#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1387938626_0" to="124812856#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1387938626_0" to="124812856#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1387938626_0" to="124812856#1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1526094877_0" to="27920078#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1526094877_0" to="27920078#0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":1526094877_0" to="27920078#0" fromLane="2" toLane="3" dir="l" state="M"/>
    <connection from=":1526094877_0" to="27920078#0" fromLane="3" toLane="4" dir="l" state="M"/>
    <connection from=":1636343531_0" to="32124637#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1636343531_0" to="32124637#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1636343531_0" to="32124637#1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1636343531_3" to="32124637#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1636343531_3" to="32124637#1" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1636343531_3" to="32124637#1" fromLane="2" toLane="3" dir="r" state="M"/>
    <connection from=":1833941877_0" to="172488482#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1833941877_1" to="-83304175#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1833941883_0" to="285716192#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1833941883_0" to="285716192#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1833941883_2" to="172488483#0" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":1833941883_3" to="-32124743" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1833941883_3" to="-32124743" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1833965838_0" to="51857517#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1833965838_0" to="51857517#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1833965838_0" to="51857517#1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1833965838_0" to="51857517#1" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":2001713465_0" to="168702040#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2001713465_0" to="168702040#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2001713465_0" to="168702040#2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":247957651_0" to="24693977#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247957651_1" to="-24693977#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247957651_1" to="-24693977#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":247957651_1" to="-24693977#0" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":249176474_0" to="22716549#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":249176474_1" to="201089423#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":249176474_1" to="201089423#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":249176474_3" to="-201089423#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":249176474_3" to="-201089423#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":249176474_5" to="22716549#0" fromLane="0" toLane="1" via=":249176474_10_0" dir="l" state="m"/>
    <connection from=":249176474_10" to="22716549#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":249176474_6" to="201089423#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":249176474_6" to="201089423#2" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":249176474_8" to="-201089423#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":249176474_8" to="-201089423#1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":267408897_0" to="32021112#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":267408897_0" to="32021112#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":267408897_0" to="32021112#0" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":267408897_3" to="32978638#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":267408897_3" to="32978638#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":267408977_0" to="32124743" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":267408977_0" to="32124743" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":267408977_2" to="-32124744" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":267408977_3" to="-32124744" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":267408977_3" to="-32124744" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":267517557_0" to="29236658#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":267517557_1" to="32124637#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":267517557_1" to="32124637#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":267517557_1" to="32124637#0" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":267517558_0" to="-24608844" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":267517558_1" to="32124634" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":267517561_0" to="-24608846#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":267517561_1" to="168702040#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":267517561_1" to="168702040#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":267517561_1" to="168702040#3" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":267517561_4" to="168702040#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":267782478_0" to="-24634414#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":267782478_1" to="-37386279" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":267782478_2" to="24634414#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":267782478_3" to="-24634414#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":267782478_4" to="-37386279" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":267782478_5" to="24634414#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":267782484_0" to="24634414#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":267782484_1" to="24634415" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":267782487_0" to="-24634415" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":32564121_0" to="32124744" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":32564121_0" to="32124744" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":32564121_2" to="-201089423#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":32564121_2" to="-201089423#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":32564122_0" to="24693977#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":32564122_1" to="201089423#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":32564122_1" to="201089423#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":32564122_3" to="-32999434#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":32564122_3" to="-32999434#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":32564122_5" to="24693977#0" fromLane="0" toLane="1" via=":32564122_9_0" dir="l" state="m"/>
    <connection from=":32564122_9" to="24693977#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":32564122_6" to="201089423#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":32564122_6" to="201089423#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":32564122_8" to="-32999434#1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":32564123_0" to="-24634414#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":32564123_1" to="32999434#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":32564123_1" to="32999434#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":32564123_3" to="32999110#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":32564123_3" to="32999110#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":32564123_5" to="-24634414#5" fromLane="0" toLane="1" via=":32564123_11_0" dir="l" state="m"/>
    <connection from=":32564123_11" to="-24634414#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":32564123_6" to="32999434#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":32564123_6" to="32999434#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":32564123_8" to="32999110#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":32564123_8" to="32999110#0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":32564123_8" to="32999110#0" fromLane="2" toLane="3" dir="l" state="M"/>
    <connection from=":371774881_0" to="32999435" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":371774881_0" to="32999435" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":371774881_0" to="32999435" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":371774881_3" to="-266565295#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":371774881_3" to="-266565295#5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":371775491_0" to="51857517#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":371775491_0" to="51857517#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":89129116_0" to="10425609#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":89129116_0" to="10425609#0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":89129116_0" to="10425609#0" fromLane="2" toLane="3" dir="l" state="M"/>
    <connection from=":cluster_1041665560_1641678966_0" to="391891458#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_0" to="201963537#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_1" to="25149219#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_2" to="201956819#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_3" to="201956811#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4" to="201963537#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4" to="201963537#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_4" to="201963537#1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_7" to="25149219#1" fromLane="0" toLane="1" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_12_0" dir="l" state="m"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_12" to="25149219#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_8" to="25149219#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_9" to="201956819#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_9" to="201956819#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_11" to="201956811#0" fromLane="0" toLane="1" via=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_13_0" dir="l" state="m"/>
    <connection from=":cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126_13" to="201956811#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_1526094852_194342371_0" to="-653473569#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1526094852_194342371_1" to="164051413" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_1526094852_194342371_2" to="-653473569#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_1526094852_194342371_3" to="164051413" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1526094852_194342371_3" to="164051413" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1757124350_1757124352_0" to="201956821#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1757124350_1757124352_0" to="201956821#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1757124350_1757124352_2" to="201956810" fromLane="0" toLane="1" via=":cluster_1757124350_1757124352_8_0" dir="l" state="m"/>
    <connection from=":cluster_1757124350_1757124352_8" to="201956810" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_1757124350_1757124352_3" to="201956820" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_1757124350_1757124352_4" to="201956821#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_1757124350_1757124352_5" to="201956810" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_1757124350_1757124352_6" to="201956820" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1757124350_1757124352_6" to="201956820" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1833965795_1833965819_0" to="168702040#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1833965795_1833965819_0" to="168702040#4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1833965795_1833965819_0" to="168702040#4" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":cluster_1833965795_1833965819_3" to="402600768#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1833965795_1833965819_3" to="402600768#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_0" to="104010475#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_0" to="104010475#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_2" to="-164051413" fromLane="0" toLane="1" via=":cluster_274083968_cluster_1200364014_1200364088_8_0" dir="l" state="m"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_8" to="-164051413" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_3" to="124812857#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_4" to="104010475#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_5" to="-164051413" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_6" to="124812857#0" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_6" to="124812857#0" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_0" to="104010439#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_0" to="104010439#1" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_2" to="201963535" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_2" to="201963535" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_4" to="-32124745" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_4" to="-32124745" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_6" to="104010460#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_6" to="104010460#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_8" to="201963535" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_8" to="201963535" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_10" to="-32124745" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190_10" to="-32124745" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_0" to="168702040#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_0" to="168702040#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_2" to="51857518#1" fromLane="0" toLane="1" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_14_0" dir="l" state="m"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_14" to="51857518#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_2" to="51857518#1" fromLane="1" toLane="2" via=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_15_0" dir="l" state="m"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_15" to="51857518#1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_4" to="51857516#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_4" to="51857516#1" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6" to="168702040#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6" to="168702040#1" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6" to="168702040#1" fromLane="2" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_6" to="168702040#1" fromLane="3" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_10" to="51857518#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_10" to="51857518#1" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_12" to="51857516#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_371462086_469470779_98101387_cluster_371462067_371775459_371775468_12" to="51857516#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_0" to="-315358253#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_1" to="168702039#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_1" to="168702039#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_3" to="402600768#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_3" to="402600768#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_5" to="-315358253#2" fromLane="0" toLane="1" via=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_9_0" dir="l" state="m"/>
    <connection from=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_9" to="-315358253#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_6" to="168702039#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_6" to="168702039#1" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_cluster_1833965782_cluster_32564118_371775504_cluster_1833965806_371781950_8" to="402600768#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":gneJ127_0" to="51857517#0.33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ127_0" to="51857517#0.33" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ127_0" to="51857517#0.33" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ127_0" to="51857517#0.33" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":gneJ136_0" to="201956821#1.68" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ136_0" to="201956821#1.68" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ136_0" to="201956821#1.68" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ14_0" to="24634414#5.51" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ14_0" to="24634414#5.51" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ254_0" to="285716192#0.83" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gneJ254_0" to="285716192#0.83" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gneJ254_0" to="285716192#0.83" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":gneJ254_0" to="285716192#0.83" fromLane="3" toLane="4" dir="s" state="M"/>

</net>
