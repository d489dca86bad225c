<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2025-04-28 13:54:55 by Eclipse SUMO netconvert Version v1_22_0+1717-02fa9803246
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="data/input_nodes.nod.xml"/>
        <edge-files value="data/input_edges.edg.xml"/>
        <connection-files value="data/input_connections.con.xml"/>
    </input>

    <output>
        <output-file value="data/pasubio_buslanes.net.xml"/>
    </output>

    <tls_building>
        <tls.ignore-internal-junction-jam value="true"/>
    </tls_building>

    <junctions>
        <check-lane-foes.all value="true"/>
    </junctions>

    <report>
        <verbose value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" checkLaneFoesAll="1" tlsIgnoreInternalJunctionJam="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-683200.41,-4929458.50" convBoundary="0.00,0.00,1827.72,1339.53" origBoundary="-346.830000,0.000000,1817.580000,2148.550000" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":0_0" function="internal">
        <lane id=":0_0_0" index="0" speed="13.89" length="51.69" shape="415.06,438.40 408.90,429.49 399.75,417.76 390.23,406.31 382.99,398.21"/>
        <lane id=":0_0_1" index="1" speed="13.89" length="51.69" shape="417.67,436.52 411.46,427.55 402.20,415.71 392.58,404.13 385.29,395.99"/>
    </edge>
    <edge id=":0_2" function="internal">
        <lane id=":0_2_0" index="0" speed="12.44" length="18.39" shape="417.67,436.52 413.64,425.44 415.21,419.03"/>
    </edge>
    <edge id=":0_16" function="internal">
        <lane id=":0_16_0" index="0" speed="12.44" length="24.55" shape="415.21,419.03 415.70,417.03 423.10,410.80 435.08,406.28"/>
    </edge>
    <edge id=":0_3" function="internal">
        <lane id=":0_3_0" index="0" speed="13.89" length="45.20" shape="438.94,419.33 396.02,433.24"/>
        <lane id=":0_3_1" index="1" speed="13.89" length="45.20" shape="438.04,416.26 395.04,430.19"/>
        <lane id=":0_3_2" index="2" speed="13.89" length="45.20" shape="437.13,413.19 394.07,427.14"/>
    </edge>
    <edge id=":0_6" function="internal">
        <lane id=":0_6_0" index="0" speed="13.89" length="19.62" shape="437.13,413.19 423.83,415.34 417.76,414.35"/>
    </edge>
    <edge id=":0_17" function="internal">
        <lane id=":0_17_0" index="0" speed="13.89" length="38.06" shape="417.76,414.35 410.75,413.19 397.91,406.74 385.29,395.99"/>
    </edge>
    <edge id=":0_7" function="internal">
        <lane id=":0_7_0" index="0" speed="13.89" length="40.26" shape="397.85,383.81 405.06,388.93 413.43,395.25 422.86,399.92 433.27,400.14"/>
    </edge>
    <edge id=":0_8" function="internal">
        <lane id=":0_8_0" index="0" speed="13.89" length="54.06" shape="395.45,386.15 403.41,393.73 412.80,406.35 421.66,419.60 427.99,429.04"/>
        <lane id=":0_8_1" index="1" speed="13.89" length="54.06" shape="395.45,386.15 403.00,394.02 411.51,407.29 419.47,421.18 425.39,430.92"/>
    </edge>
    <edge id=":0_10" function="internal">
        <lane id=":0_10_0" index="0" speed="12.16" length="37.13" shape="395.45,386.15 406.73,396.17 410.40,408.13 407.09,417.06"/>
    </edge>
    <edge id=":0_18" function="internal">
        <lane id=":0_18_0" index="0" speed="12.16" length="16.90" shape="407.09,417.06 406.25,419.34 394.07,427.14"/>
    </edge>
    <edge id=":0_11" function="internal">
        <lane id=":0_11_0" index="0" speed="8.04" length="19.23" shape="389.77,413.72 391.68,411.97 391.19,408.80 388.29,404.21 382.99,398.21"/>
    </edge>
    <edge id=":0_12" function="internal">
        <lane id=":0_12_0" index="0" speed="13.89" length="45.49" shape="389.77,413.72 433.27,400.14"/>
        <lane id=":0_12_1" index="1" speed="13.89" length="45.49" shape="390.75,416.77 434.18,403.21"/>
        <lane id=":0_12_2" index="2" speed="13.89" length="45.49" shape="391.72,419.82 435.08,406.28"/>
    </edge>
    <edge id=":0_15" function="internal">
        <lane id=":0_15_0" index="0" speed="13.89" length="18.83" shape="391.72,419.82 401.54,417.92 410.29,419.12"/>
    </edge>
    <edge id=":0_19" function="internal">
        <lane id=":0_19_0" index="0" speed="13.89" length="19.43" shape="410.29,419.12 410.43,419.13 418.38,423.47 425.39,430.92"/>
    </edge>
    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="10.46" length="18.48" shape="928.30,297.26 926.18,293.77 922.90,291.32 918.44,289.91 912.83,289.54"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" speed="13.89" length="34.53" shape="931.29,296.12 916.23,265.11"/>
        <lane id=":1_1_1" index="1" speed="13.89" length="34.53" shape="934.28,294.97 919.17,263.85"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="5.95" length="9.13" shape="941.30,287.72 938.70,288.22 937.17,289.40 936.69,291.27 937.27,293.83"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="13.89" length="28.54" shape="941.30,287.72 912.83,289.54"/>
        <lane id=":1_4_1" index="1" speed="13.89" length="28.54" shape="941.24,284.52 912.75,286.34"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" speed="13.30" length="13.63" shape="941.18,281.31 934.47,280.50 928.56,277.31 928.46,277.20"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" speed="13.30" length="16.39" shape="928.46,277.20 923.46,271.77 919.17,263.85"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="10.72" length="17.97" shape="928.55,259.85 931.36,265.00 934.38,268.66 937.60,270.83 941.01,271.51"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" speed="13.89" length="35.16" shape="928.55,259.85 932.31,270.25 934.59,280.20 936.03,288.47 937.27,293.83"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" speed="10.88" length="15.39" shape="925.60,261.11 928.58,271.02 927.93,276.02"/>
        <lane id=":1_9_1" index="1" speed="9.86" length="8.37" shape="922.66,262.37 925.12,270.36"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" speed="10.88" length="20.19" shape="927.93,276.02 927.54,278.94 922.32,284.25 912.75,286.34"/>
        <lane id=":1_16_1" index="0" speed="9.86" length="20.60" shape="925.12,270.36 925.16,270.47 924.48,277.00 920.39,281.40 912.67,283.14"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" speed="5.82" length="9.12" shape="912.37,271.07 915.00,270.66 916.52,269.54 916.93,267.68 916.23,265.11"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" speed="13.89" length="28.63" shape="912.37,271.07 941.01,271.51"/>
        <lane id=":1_12_1" index="1" speed="13.89" length="28.63" shape="912.45,274.27 941.07,274.71"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" speed="13.68" length="17.82" shape="912.53,277.47 920.97,278.40 927.90,281.43 929.18,282.64"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" speed="13.68" length="13.97" shape="929.18,282.64 933.34,286.58 937.27,293.83"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" allow="bus" speed="13.89" length="21.62" shape="805.49,976.75 799.71,975.66 795.59,976.13 791.59,977.90 786.14,980.66"/>
        <lane id=":10_0_1" index="1" allow="bus" speed="13.89" length="21.62" shape="806.34,973.67 800.30,972.52 795.66,972.95 790.97,974.77 784.77,977.77"/>
    </edge>
    <edge id=":10_2" function="internal">
        <lane id=":10_2_0" index="0" allow="bus" speed="13.89" length="26.62" shape="806.34,973.67 797.36,970.80 790.54,967.79 785.91,964.63 783.44,961.32"/>
    </edge>
    <edge id=":10_3" function="internal">
        <lane id=":10_3_0" index="0" allow="bus" speed="7.51" length="20.55" shape="806.34,973.67 799.55,971.12 796.76,968.35 797.97,965.35 803.18,962.12"/>
    </edge>
    <edge id=":10_4" function="internal">
        <lane id=":10_4_0" index="0" speed="13.89" length="23.30" shape="805.87,967.92 784.77,977.77"/>
        <lane id=":10_4_1" index="1" speed="13.89" length="23.30" shape="804.52,965.02 783.40,974.88"/>
    </edge>
    <edge id=":10_6" function="internal">
        <lane id=":10_6_0" index="0" speed="10.16" length="7.15" shape="804.52,965.02 797.78,967.39"/>
    </edge>
    <edge id=":10_7" function="internal">
        <lane id=":10_7_0" index="0" speed="3.65" length="1.44" shape="804.52,965.02 803.10,964.80"/>
    </edge>
    <edge id=":10_15" function="internal">
        <lane id=":10_15_0" index="0" speed="10.16" length="17.23" shape="797.78,967.39 797.03,967.65 791.02,967.91 786.49,965.80 783.44,961.32"/>
    </edge>
    <edge id=":10_16" function="internal">
        <lane id=":10_16_0" index="0" speed="3.65" length="3.23" shape="803.10,964.80 802.40,964.24 802.43,963.35 803.18,962.12"/>
    </edge>
    <edge id=":10_8" function="internal">
        <lane id=":10_8_0" index="0" speed="8.53" length="16.85" shape="786.41,960.11 788.17,962.03 791.33,962.52 795.89,961.58 801.83,959.21"/>
    </edge>
    <edge id=":10_9" function="internal">
        <lane id=":10_9_0" index="0" speed="8.85" length="16.83" shape="786.41,960.11 787.92,965.23 787.93,969.40 786.42,972.61 783.40,974.88"/>
    </edge>
    <edge id=":10_10" function="internal">
        <lane id=":10_10_0" index="0" speed="3.65" length="1.44" shape="786.41,960.11 786.12,961.53"/>
    </edge>
    <edge id=":10_17" function="internal">
        <lane id=":10_17_0" index="0" speed="3.65" length="3.23" shape="786.12,961.53 785.53,962.20 784.64,962.13 783.44,961.32"/>
    </edge>
    <edge id=":10_11" function="internal">
        <lane id=":10_11_0" index="0" speed="6.73" length="9.30" shape="780.66,969.09 782.70,967.72 783.85,965.97 784.09,963.83 783.44,961.32"/>
    </edge>
    <edge id=":10_12" function="internal">
        <lane id=":10_12_0" index="0" speed="13.89" length="23.35" shape="780.66,969.09 801.83,959.21"/>
        <lane id=":10_12_1" index="1" speed="13.89" length="23.35" shape="782.03,971.98 803.18,962.12"/>
    </edge>
    <edge id=":10_14" function="internal">
        <lane id=":10_14_0" index="0" speed="3.65" length="1.44" shape="782.03,971.98 783.46,972.19"/>
    </edge>
    <edge id=":10_18" function="internal">
        <lane id=":10_18_0" index="0" speed="3.65" length="3.23" shape="783.46,972.19 784.16,972.74 784.14,973.64 783.40,974.88"/>
    </edge>
    <edge id=":12_0" function="internal">
        <lane id=":12_0_0" index="0" speed="13.89" length="15.13" shape="703.96,1019.58 700.17,1021.92 697.96,1024.17 695.74,1026.39 691.92,1028.66"/>
        <lane id=":12_0_1" index="1" speed="13.89" length="15.13" shape="702.59,1016.68 698.81,1019.02 696.62,1021.26 694.41,1023.48 690.60,1025.74"/>
        <lane id=":12_0_2" index="2" speed="13.89" length="15.13" shape="701.22,1013.79 697.46,1016.12 695.28,1018.36 693.08,1020.57 689.29,1022.82"/>
    </edge>
    <edge id=":12_3" function="internal">
        <lane id=":12_3_0" index="0" speed="8.63" length="7.14" shape="701.22,1013.79 697.35,1014.79 694.30,1014.01"/>
    </edge>
    <edge id=":12_9" function="internal">
        <lane id=":12_9_0" index="0" speed="8.63" length="9.86" shape="694.30,1014.01 693.88,1013.91 690.82,1011.17 688.17,1006.55"/>
    </edge>
    <edge id=":12_4" function="internal">
        <lane id=":12_4_0" index="0" speed="6.45" length="9.03" shape="691.10,1005.26 692.42,1007.37 694.08,1008.53 696.10,1008.74 698.48,1008.01"/>
        <lane id=":12_4_1" index="1" speed="7.27" length="11.77" shape="691.10,1005.26 692.99,1008.65 695.07,1010.71 697.36,1011.47 699.85,1010.90"/>
    </edge>
    <edge id=":12_6" function="internal">
        <lane id=":12_6_0" index="0" speed="8.71" length="16.92" shape="691.10,1005.26 692.73,1010.32 692.76,1014.44 691.17,1017.64 687.98,1019.90"/>
    </edge>
    <edge id=":12_7" function="internal">
        <lane id=":12_7_0" index="0" allow="bus" speed="7.37" length="11.83" shape="686.67,1016.98 688.67,1015.47 689.59,1013.23 689.43,1010.26 688.17,1006.55"/>
    </edge>
    <edge id=":12_8" function="internal">
        <lane id=":12_8_0" index="0" allow="bus" speed="13.89" length="14.91" shape="686.67,1016.98 689.49,1015.16 691.77,1012.92 694.45,1010.46 698.48,1008.01"/>
    </edge>
    <edge id=":13_0" function="internal">
        <lane id=":13_0_0" index="0" speed="13.89" length="1.56" shape="232.69,1215.10 234.12,1214.54"/>
        <lane id=":13_0_1" index="1" speed="13.89" length="1.56" shape="233.99,1218.02 235.46,1217.44"/>
    </edge>
    <edge id=":14_0" function="internal">
        <lane id=":14_0_0" index="0" speed="13.89" length="8.26" shape="305.26,1181.87 312.69,1178.84"/>
        <lane id=":14_0_1" index="1" speed="13.89" length="8.26" shape="306.59,1184.78 313.94,1181.79"/>
        <lane id=":14_0_2" index="2" speed="13.89" length="8.26" shape="306.59,1184.78 309.02,1184.25 310.87,1184.71 312.72,1185.20 315.18,1184.73"/>
    </edge>
    <edge id=":15_0" function="internal">
        <lane id=":15_0_0" index="0" speed="7.55" length="12.18" shape="1357.69,720.40 1355.58,716.93 1353.35,714.77 1351.00,713.93 1348.53,714.42"/>
    </edge>
    <edge id=":15_1" function="internal">
        <lane id=":15_1_0" index="0" speed="13.89" length="21.26" shape="1360.56,718.98 1351.44,699.78"/>
    </edge>
    <edge id=":15_2" function="internal">
        <lane id=":15_2_0" index="0" speed="6.41" length="9.03" shape="1368.94,708.76 1366.83,710.08 1365.69,711.75 1365.51,713.77 1366.29,716.13"/>
    </edge>
    <edge id=":15_3" function="internal">
        <lane id=":15_3_0" index="0" speed="13.89" length="21.25" shape="1368.94,708.76 1362.95,710.88 1358.52,711.65 1354.20,712.40 1348.53,714.42"/>
        <lane id=":15_3_1" index="1" speed="13.89" length="21.25" shape="1367.61,705.84 1361.62,707.96 1357.20,708.74 1352.88,709.48 1347.21,711.51"/>
    </edge>
    <edge id=":15_5" function="internal">
        <lane id=":15_5_0" index="0" speed="8.73" length="5.81" shape="1366.29,702.93 1361.12,704.62 1360.75,704.62"/>
    </edge>
    <edge id=":15_12" function="internal">
        <lane id=":15_12_0" index="0" speed="8.73" length="11.40" shape="1360.75,704.62 1356.93,704.66 1353.70,703.04 1351.44,699.78"/>
    </edge>
    <edge id=":15_6" function="internal">
        <lane id=":15_6_0" index="0" allow="bus" speed="6.54" length="9.26" shape="1357.31,697.22 1358.62,699.33 1360.33,700.48 1362.43,700.69 1364.92,699.94"/>
    </edge>
    <edge id=":15_7" function="internal">
        <lane id=":15_7_0" index="0" speed="13.89" length="21.02" shape="1357.31,697.22 1366.29,716.13"/>
        <lane id=":15_7_1" index="1" speed="13.89" length="21.02" shape="1354.37,698.50 1363.43,717.56"/>
    </edge>
    <edge id=":15_9" function="internal">
        <lane id=":15_9_0" index="0" speed="8.70" length="3.31" shape="1354.37,698.50 1355.11,701.72"/>
    </edge>
    <edge id=":15_13" function="internal">
        <lane id=":15_13_0" index="0" speed="8.70" length="13.47" shape="1355.11,701.72 1355.25,702.37 1354.35,705.82 1351.67,708.87 1347.21,711.51"/>
    </edge>
    <edge id=":15_10" function="internal">
        <lane id=":15_10_0" index="0" allow="bus" speed="7.36" length="11.70" shape="1345.89,708.59 1349.17,706.71 1351.19,704.61 1351.95,702.30 1351.44,699.78"/>
    </edge>
    <edge id=":15_11" function="internal">
        <lane id=":15_11_0" index="0" allow="bus" speed="13.89" length="20.91" shape="1345.89,708.59 1364.92,699.94"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" speed="13.89" length="0.33" shape="102.28,653.27 102.65,653.67"/>
        <lane id=":16_0_1" index="1" speed="13.89" length="0.33" shape="99.99,655.50 100.22,655.75"/>
        <lane id=":16_0_2" index="2" speed="13.89" length="0.33" shape="97.71,657.74 97.78,657.82"/>
    </edge>
    <edge id=":17_0" function="internal">
        <lane id=":17_0_0" index="0" speed="6.51" length="9.01" shape="212.99,744.59 210.89,745.87 209.69,747.52 209.41,749.54 210.04,751.92"/>
    </edge>
    <edge id=":17_1" function="internal">
        <lane id=":17_1_0" index="0" speed="3.65" length="4.67" shape="212.99,744.59 211.58,744.33 210.89,743.75 210.95,742.86 211.74,741.65"/>
    </edge>
    <edge id=":17_2" function="internal">
        <lane id=":17_2_0" index="0" speed="11.27" length="25.10" shape="192.10,729.05 197.41,735.96 202.46,740.37 207.23,742.26 211.74,741.65"/>
    </edge>
    <edge id=":17_3" function="internal">
        <lane id=":17_3_0" index="0" speed="13.89" length="28.88" shape="192.10,729.05 196.70,734.84 201.69,740.15 206.37,745.63 210.04,751.92"/>
        <lane id=":17_3_1" index="1" speed="13.89" length="28.88" shape="189.44,730.83 193.99,736.53 198.88,741.67 203.47,746.96 207.09,753.17"/>
    </edge>
    <edge id=":18_0" function="internal">
        <lane id=":18_0_0" index="0" speed="7.45" length="11.93" shape="514.79,621.84 513.22,619.75 510.95,618.74 507.98,618.83 504.30,620.01"/>
    </edge>
    <edge id=":18_1" function="internal">
        <lane id=":18_1_0" index="0" speed="13.89" length="15.19" shape="514.79,621.84 512.80,618.65 510.31,615.73 507.81,612.82 505.80,609.64"/>
    </edge>
    <edge id=":18_2" function="internal">
        <lane id=":18_2_0" index="0" allow="bus" speed="8.40" length="4.93" shape="514.79,621.84 513.80,617.98 514.02,617.05"/>
    </edge>
    <edge id=":18_12" function="internal">
        <lane id=":18_12_0" index="0" allow="bus" speed="8.40" length="11.42" shape="514.02,617.05 514.62,614.61 517.24,611.74 521.66,609.36"/>
    </edge>
    <edge id=":18_3" function="internal">
        <lane id=":18_3_0" index="0" speed="7.01" length="11.03" shape="522.85,612.33 519.70,613.97 517.80,615.88 517.13,618.06 517.69,620.50"/>
    </edge>
    <edge id=":18_4" function="internal">
        <lane id=":18_4_0" index="0" speed="13.89" length="20.07" shape="522.85,612.33 504.30,620.01"/>
    </edge>
    <edge id=":18_5" function="internal">
        <lane id=":18_5_0" index="0" speed="9.20" length="6.45" shape="522.85,612.33 518.19,613.37 516.51,613.35"/>
    </edge>
    <edge id=":18_13" function="internal">
        <lane id=":18_13_0" index="0" speed="9.20" length="11.80" shape="516.51,613.35 513.03,613.29 508.51,612.05 505.80,609.64"/>
    </edge>
    <edge id=":18_6" function="internal">
        <lane id=":18_6_0" index="0" allow="bus" speed="6.83" length="9.58" shape="513.91,605.83 515.38,608.14 517.16,609.50 519.26,609.90 521.66,609.36"/>
    </edge>
    <edge id=":18_7" function="internal">
        <lane id=":18_7_0" index="0" speed="13.89" length="15.21" shape="513.91,605.83 515.57,610.37 516.23,614.03 516.68,617.26 517.69,620.50"/>
    </edge>
    <edge id=":18_8" function="internal">
        <lane id=":18_8_0" index="0" speed="8.49" length="6.36" shape="511.01,607.19 512.06,611.10 511.56,613.36"/>
    </edge>
    <edge id=":18_14" function="internal">
        <lane id=":18_14_0" index="0" speed="8.49" length="10.21" shape="511.56,613.36 511.29,614.53 508.71,617.51 504.30,620.01"/>
    </edge>
    <edge id=":18_9" function="internal">
        <lane id=":18_9_0" index="0" speed="6.46" length="9.11" shape="503.04,617.07 505.17,615.77 506.33,614.10 506.55,612.06 505.80,609.64"/>
    </edge>
    <edge id=":18_10" function="internal">
        <lane id=":18_10_0" index="0" allow="bus" speed="13.89" length="20.15" shape="503.04,617.07 521.66,609.36"/>
    </edge>
    <edge id=":18_11" function="internal">
        <lane id=":18_11_0" index="0" speed="8.57" length="5.66" shape="503.04,617.07 507.02,616.20 508.60,616.32"/>
    </edge>
    <edge id=":18_15" function="internal">
        <lane id=":18_15_0" index="0" speed="8.57" length="10.44" shape="508.60,616.32 511.40,616.53 515.27,617.98 517.69,620.50"/>
    </edge>
    <edge id=":19_0" function="internal">
        <lane id=":19_0_0" index="0" speed="6.47" length="9.03" shape="612.59,835.28 611.27,833.17 609.61,832.01 607.58,831.78 605.21,832.50"/>
    </edge>
    <edge id=":19_1" function="internal">
        <lane id=":19_1_0" index="0" speed="13.89" length="14.42" shape="612.59,835.28 606.67,822.13"/>
    </edge>
    <edge id=":19_2" function="internal">
        <lane id=":19_2_0" index="0" speed="7.90" length="4.03" shape="612.59,835.28 611.53,831.50 611.54,831.39"/>
    </edge>
    <edge id=":19_9" function="internal">
        <lane id=":19_9_0" index="0" speed="7.90" length="10.16" shape="611.54,831.39 611.94,828.34 613.84,825.78 617.22,823.84"/>
    </edge>
    <edge id=":19_3" function="internal">
        <lane id=":19_3_0" index="0" speed="6.70" length="9.28" shape="609.58,820.79 610.94,822.91 612.67,824.13 614.76,824.43 617.22,823.84"/>
    </edge>
    <edge id=":19_4" function="internal">
        <lane id=":19_4_0" index="0" speed="13.89" length="14.47" shape="609.58,820.79 615.52,833.99"/>
    </edge>
    <edge id=":19_5" function="internal">
        <lane id=":19_5_0" index="0" speed="8.03" length="4.11" shape="609.58,820.79 610.68,824.52 610.65,824.74"/>
    </edge>
    <edge id=":19_10" function="internal">
        <lane id=":19_10_0" index="0" speed="8.03" length="10.13" shape="610.65,824.74 610.32,827.71 608.49,830.37 605.21,832.50"/>
    </edge>
    <edge id=":19_6" function="internal">
        <lane id=":19_6_0" index="0" speed="6.54" length="9.09" shape="603.86,829.60 605.96,828.23 607.13,826.53 607.37,824.50 606.67,822.13"/>
    </edge>
    <edge id=":19_7" function="internal">
        <lane id=":19_7_0" index="0" speed="13.89" length="14.55" shape="603.86,829.60 617.22,823.84"/>
    </edge>
    <edge id=":19_8" function="internal">
        <lane id=":19_8_0" index="0" speed="7.97" length="14.26" shape="603.86,829.60 607.61,828.47 610.81,828.82 613.44,830.66 615.52,833.99"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="6.88" length="10.13" shape="730.35,321.11 728.97,318.51 727.20,316.93 725.05,316.39 722.50,316.88"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" speed="6.21" length="9.05" shape="736.99,313.27 734.62,314.15 733.22,315.56 732.79,317.51 733.34,319.98"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" speed="13.89" length="15.41" shape="736.99,313.27 732.63,314.13 729.64,314.70 726.69,315.45 722.50,316.88"/>
        <lane id=":2_2_1" index="1" speed="13.89" length="15.41" shape="736.32,310.14 731.83,311.03 728.75,311.62 725.72,312.40 721.40,313.87"/>
        <lane id=":2_2_2" index="2" speed="13.89" length="15.41" shape="735.65,307.01 731.03,307.93 727.86,308.54 724.74,309.35 720.30,310.87"/>
    </edge>
    <edge id=":20_0" function="internal">
        <lane id=":20_0_0" index="0" speed="13.89" length="18.05" shape="441.82,479.99 438.87,477.01 435.05,474.12 431.01,471.48 427.40,469.24"/>
    </edge>
    <edge id=":20_1" function="internal">
        <lane id=":20_1_0" index="0" speed="13.89" length="17.86" shape="441.82,479.99 439.47,477.18 436.95,474.28 434.16,470.67 431.00,465.74"/>
        <lane id=":20_1_1" index="1" speed="13.89" length="17.86" shape="441.82,479.99 439.90,476.92 438.32,473.46 436.48,469.29 433.77,464.13"/>
    </edge>
    <edge id=":21_0" function="internal">
        <lane id=":21_0_0" index="0" speed="13.89" length="0.92" shape="358.13,368.64 358.54,368.59 358.82,368.57 359.10,368.59 359.50,368.65"/>
        <lane id=":21_0_1" index="1" speed="13.89" length="0.92" shape="358.56,371.81 358.69,371.79 358.79,371.79 358.88,371.79 359.01,371.81"/>
    </edge>
    <edge id=":22_0" function="internal">
        <lane id=":22_0_0" index="0" speed="13.89" length="18.23" shape="446.73,446.73 447.30,452.00 447.48,455.67 448.09,459.23 449.90,464.13"/>
        <lane id=":22_0_1" index="1" speed="13.89" length="18.23" shape="443.56,447.22 444.17,452.74 444.40,456.58 445.06,460.29 446.97,465.43"/>
    </edge>
    <edge id=":22_2" function="internal">
        <lane id=":22_2_0" index="0" speed="13.89" length="18.43" shape="440.10,448.38 449.90,464.13"/>
        <lane id=":22_2_1" index="1" speed="13.89" length="18.43" shape="437.27,449.88 446.97,465.43"/>
    </edge>
    <edge id=":23_0" function="internal">
        <lane id=":23_0_0" index="0" speed="6.82" length="10.19" shape="803.33,509.52 802.05,507.38 800.20,506.23 797.79,506.05 794.81,506.87"/>
    </edge>
    <edge id=":23_1" function="internal">
        <lane id=":23_1_0" index="0" speed="13.89" length="17.77" shape="803.33,509.52 801.62,505.71 799.46,501.53 797.29,497.35 795.59,493.54"/>
    </edge>
    <edge id=":23_2" function="internal">
        <lane id=":23_2_0" index="0" speed="8.47" length="15.80" shape="803.33,509.52 801.89,504.43 801.82,500.41 803.13,497.46 805.80,495.59"/>
    </edge>
    <edge id=":23_3" function="internal">
        <lane id=":23_3_0" index="0" speed="13.89" length="14.39" shape="806.98,498.56 793.62,503.90"/>
    </edge>
    <edge id=":23_4" function="internal">
        <lane id=":23_4_0" index="0" speed="7.97" length="4.07" shape="806.98,498.56 803.18,499.48 803.02,499.45"/>
    </edge>
    <edge id=":23_10" function="internal">
        <lane id=":23_10_0" index="0" speed="7.97" length="10.19" shape="803.02,499.45 800.01,498.95 797.48,496.97 795.59,493.54"/>
    </edge>
    <edge id=":23_5" function="internal">
        <lane id=":23_5_0" index="0" speed="6.47" length="9.03" shape="798.58,492.41 799.78,494.58 801.38,495.83 803.39,496.17 805.80,495.59"/>
    </edge>
    <edge id=":23_6" function="internal">
        <lane id=":23_6_0" index="0" speed="8.06" length="14.21" shape="798.58,492.41 799.44,496.22 798.90,499.41 796.96,501.97 793.62,503.90"/>
    </edge>
    <edge id=":23_7" function="internal">
        <lane id=":23_7_0" index="0" speed="3.65" length="4.67" shape="798.58,492.41 798.26,493.81 797.65,494.47 796.76,494.38 795.59,493.54"/>
    </edge>
    <edge id=":23_8" function="internal">
        <lane id=":23_8_0" index="0" allow="bus" speed="6.58" length="9.12" shape="792.43,500.93 794.56,499.69 795.80,498.05 796.14,496.00 795.59,493.54"/>
    </edge>
    <edge id=":23_9" function="internal">
        <lane id=":23_9_0" index="0" allow="bus" speed="13.89" length="14.40" shape="792.43,500.93 805.80,495.59"/>
    </edge>
    <edge id=":24_0" function="internal">
        <lane id=":24_0_0" index="0" speed="4.32" length="1.13" shape="486.39,887.64 486.09,887.79 485.90,887.93 485.76,888.12 485.61,888.41"/>
    </edge>
    <edge id=":24_1" function="internal">
        <lane id=":24_1_0" index="0" speed="6.88" length="3.40" shape="482.72,887.05 483.17,886.16 483.58,885.60 484.15,885.18 485.04,884.74"/>
    </edge>
    <edge id=":26_0" function="internal">
        <lane id=":26_0_0" index="0" speed="3.65" length="4.67" shape="715.67,794.50 715.96,793.09 716.55,792.41 717.44,792.48 718.63,793.29"/>
    </edge>
    <edge id=":26_1" function="internal">
        <lane id=":26_1_0" index="0" speed="6.52" length="8.48" shape="721.28,786.20 719.40,787.52 718.33,789.14 718.07,791.07 718.63,793.29"/>
    </edge>
    <edge id=":26_2" function="internal">
        <lane id=":26_2_0" index="0" speed="8.04" length="10.35" shape="707.32,787.91 710.97,787.07 714.07,787.69 716.63,789.76 716.70,789.89"/>
    </edge>
    <edge id=":26_3" function="internal">
        <lane id=":26_3_0" index="0" speed="8.04" length="3.91" shape="716.70,789.89 718.63,793.29"/>
    </edge>
    <edge id=":26.-170_0" function="internal">
        <lane id=":26.-170_0_0" index="0" speed="13.89" length="8.00" shape="675.29,551.28 667.87,554.26"/>
    </edge>
    <edge id=":27_0" function="internal">
        <lane id=":27_0_0" index="0" speed="13.89" length="11.02" shape="960.53,897.73 957.47,898.63 955.16,898.51 952.84,898.40 949.79,899.32"/>
        <lane id=":27_0_1" index="1" speed="13.89" length="11.02" shape="959.16,894.84 956.10,895.74 953.78,895.63 951.46,895.52 948.40,896.44"/>
    </edge>
    <edge id=":27_2" function="internal">
        <lane id=":27_2_0" index="0" speed="7.80" length="2.34" shape="957.79,891.95 955.48,892.30"/>
    </edge>
    <edge id=":27_5" function="internal">
        <lane id=":27_5_0" index="0" speed="7.80" length="11.71" shape="955.48,892.30 955.30,892.33 952.90,891.05 950.59,888.13 948.38,883.55"/>
    </edge>
    <edge id=":27_3" function="internal">
        <lane id=":27_3_0" index="0" speed="6.52" length="8.59" shape="945.62,890.68 947.55,889.38 948.66,887.76 948.94,885.82 948.38,883.55"/>
    </edge>
    <edge id=":27_4" function="internal">
        <lane id=":27_4_0" index="0" allow="bus" speed="13.89" length="10.44" shape="947.01,893.56 956.42,889.06"/>
    </edge>
    <edge id=":28_0" function="internal">
        <lane id=":28_0_0" index="0" speed="13.89" length="11.24" shape="879.92,712.53 875.85,702.06"/>
    </edge>
    <edge id=":28_1" function="internal">
        <lane id=":28_1_0" index="0" speed="6.38" length="4.14" shape="883.06,705.07 880.66,705.75 879.03,705.53"/>
    </edge>
    <edge id=":28_2" function="internal">
        <lane id=":28_2_0" index="0" speed="6.38" length="4.89" shape="879.03,705.53 878.66,705.48 877.06,704.25 875.85,702.06"/>
    </edge>
    <edge id=":29_0" function="internal">
        <lane id=":29_0_0" index="0" speed="13.89" length="14.75" shape="1152.67,803.34 1148.99,805.57 1146.86,807.75 1144.75,809.96 1141.09,812.24"/>
        <lane id=":29_0_1" index="1" speed="13.89" length="14.75" shape="1151.35,800.43 1147.65,802.66 1145.52,804.85 1143.39,807.06 1139.72,809.35"/>
    </edge>
    <edge id=":29_2" function="internal">
        <lane id=":29_2_0" index="0" speed="7.93" length="3.95" shape="1151.35,800.43 1147.56,801.53"/>
    </edge>
    <edge id=":29_8" function="internal">
        <lane id=":29_8_0" index="0" speed="7.93" length="10.39" shape="1147.56,801.53 1144.36,801.14 1141.77,799.23 1139.77,795.83"/>
    </edge>
    <edge id=":29_3" function="internal">
        <lane id=":29_3_0" index="0" allow="bus" speed="6.43" length="9.03" shape="1142.73,794.62 1143.99,796.76 1145.63,797.96 1147.64,798.21 1150.03,797.52"/>
    </edge>
    <edge id=":29_4" function="internal">
        <lane id=":29_4_0" index="0" speed="8.84" length="16.81" shape="1142.73,794.62 1144.25,799.72 1144.26,803.87 1142.75,807.08 1139.72,809.35"/>
        <lane id=":29_4_1" index="1" speed="8.17" length="14.23" shape="1142.73,794.62 1143.71,798.42 1143.31,801.67 1141.52,804.34 1138.35,806.46"/>
    </edge>
    <edge id=":29_6" function="internal">
        <lane id=":29_6_0" index="0" allow="bus" speed="6.71" length="9.27" shape="1136.98,803.56 1139.02,802.19 1140.17,800.45 1140.42,798.33 1139.77,795.83"/>
    </edge>
    <edge id=":29_7" function="internal">
        <lane id=":29_7_0" index="0" allow="bus" speed="13.89" length="14.38" shape="1136.98,803.56 1150.03,797.52"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" speed="9.69" length="13.17" shape="455.10,414.76 451.36,416.45 448.57,418.43 446.73,420.70 445.84,423.27"/>
        <lane id=":3_0_1" index="1" speed="10.38" length="15.20" shape="455.10,414.76 449.87,416.89 446.06,418.94 443.66,420.91 442.68,422.79"/>
    </edge>
    <edge id=":3_2" function="internal">
        <lane id=":3_2_0" index="0" speed="13.89" length="16.38" shape="455.10,414.76 439.13,419.27"/>
        <lane id=":3_2_1" index="1" speed="13.89" length="16.38" shape="453.99,411.76 438.23,416.20"/>
        <lane id=":3_2_2" index="2" speed="13.89" length="16.38" shape="452.88,408.76 437.32,413.13"/>
    </edge>
    <edge id=":3_5" function="internal">
        <lane id=":3_5_0" index="0" speed="13.89" length="15.47" shape="433.46,400.09 437.84,398.92 440.83,398.10 443.78,397.16 448.04,395.63"/>
        <lane id=":3_5_1" index="1" speed="13.89" length="15.47" shape="434.37,403.16 438.80,401.97 441.84,401.14 444.83,400.18 449.15,398.63"/>
        <lane id=":3_5_2" index="2" speed="13.89" length="15.47" shape="435.28,406.23 439.77,405.02 442.85,404.18 445.88,403.21 450.26,401.64"/>
    </edge>
    <edge id=":30_0" function="internal">
        <lane id=":30_0_0" index="0" allow="bus" speed="13.89" length="8.40" shape="1374.91,695.39 1376.95,693.92 1377.90,692.28 1378.85,690.65 1380.90,689.19"/>
        <lane id=":30_0_1" index="1" allow="bus" speed="13.89" length="8.40" shape="1374.91,695.39 1382.20,692.12"/>
    </edge>
    <edge id=":31_0" function="internal">
        <lane id=":31_0_0" index="0" allow="bus" speed="13.89" length="8.00" shape="1409.06,680.16 1416.37,676.91"/>
    </edge>
    <edge id=":32_0" function="internal">
        <lane id=":32_0_0" index="0" speed="7.41" length="11.90" shape="989.05,432.18 987.58,430.08 985.36,429.05 982.37,429.09 978.64,430.20"/>
    </edge>
    <edge id=":32_1" function="internal">
        <lane id=":32_1_0" index="0" speed="13.89" length="14.99" shape="989.05,432.18 987.31,429.29 985.14,426.92 982.79,424.12 980.53,419.95"/>
    </edge>
    <edge id=":32_2" function="internal">
        <lane id=":32_2_0" index="0" speed="7.96" length="4.10" shape="989.05,432.18 988.08,428.38 988.10,428.21"/>
    </edge>
    <edge id=":32_13" function="internal">
        <lane id=":32_13_0" index="0" speed="7.96" length="10.18" shape="988.10,428.21 988.57,425.20 990.52,422.65 993.94,420.72"/>
    </edge>
    <edge id=":32_3" function="internal">
        <lane id=":32_3_0" index="0" allow="bus" speed="6.46" length="9.03" shape="995.10,423.70 992.94,424.92 991.70,426.54 991.39,428.55 992.01,430.95"/>
    </edge>
    <edge id=":32_4" function="internal">
        <lane id=":32_4_0" index="0" allow="bus" speed="13.89" length="17.70" shape="995.10,423.70 978.64,430.20"/>
    </edge>
    <edge id=":32_5" function="internal">
        <lane id=":32_5_0" index="0" allow="bus" speed="8.54" length="5.53" shape="995.10,423.70 991.09,424.46 989.64,424.32"/>
    </edge>
    <edge id=":32_14" function="internal">
        <lane id=":32_14_0" index="0" allow="bus" speed="8.54" length="10.54" shape="989.64,424.32 986.69,424.03 982.86,422.51 980.53,419.95"/>
    </edge>
    <edge id=":32_6" function="internal">
        <lane id=":32_6_0" index="0" speed="6.62" length="9.25" shape="986.45,417.51 987.73,419.69 989.41,420.95 991.48,421.30 993.94,420.72"/>
    </edge>
    <edge id=":32_7" function="internal">
        <lane id=":32_7_0" index="0" speed="13.89" length="14.54" shape="986.45,417.51 992.01,430.95"/>
    </edge>
    <edge id=":32_8" function="internal">
        <lane id=":32_8_0" index="0" speed="8.65" length="7.11" shape="986.45,417.51 987.23,421.39 986.31,424.40"/>
    </edge>
    <edge id=":32_15" function="internal">
        <lane id=":32_15_0" index="0" speed="8.65" length="9.81" shape="986.31,424.40 986.19,424.80 983.32,427.73 978.64,430.20"/>
    </edge>
    <edge id=":32_9" function="internal">
        <lane id=":32_9_0" index="0" speed="6.48" length="9.03" shape="977.45,427.23 979.60,425.99 980.83,424.37 981.14,422.35 980.53,419.95"/>
        <lane id=":32_9_1" index="1" speed="7.30" length="11.75" shape="977.45,427.23 980.90,425.47 983.06,423.47 983.92,421.22 983.49,418.73"/>
    </edge>
    <edge id=":32_11" function="internal">
        <lane id=":32_11_0" index="0" speed="13.89" length="17.72" shape="977.45,427.23 993.94,420.72"/>
    </edge>
    <edge id=":32_12" function="internal">
        <lane id=":32_12_0" index="0" speed="8.53" length="5.61" shape="977.45,427.23 981.45,426.45 982.98,426.59"/>
    </edge>
    <edge id=":32_16" function="internal">
        <lane id=":32_16_0" index="0" speed="8.53" length="10.47" shape="982.98,426.59 985.84,426.86 989.67,428.39 992.01,430.95"/>
    </edge>
    <edge id=":33_0" function="internal">
        <lane id=":33_0_0" index="0" speed="6.46" length="9.03" shape="1070.41,627.89 1069.14,625.76 1067.49,624.56 1065.48,624.30 1063.09,624.98"/>
    </edge>
    <edge id=":33_1" function="internal">
        <lane id=":33_1_0" index="0" speed="13.89" length="15.41" shape="1070.41,627.89 1064.49,613.67"/>
    </edge>
    <edge id=":33_2" function="internal">
        <lane id=":33_2_0" index="0" speed="11.40" length="2.20" shape="1070.41,627.89 1070.31,625.69"/>
    </edge>
    <edge id=":33_5" function="internal">
        <lane id=":33_5_0" index="0" speed="11.40" length="27.05" shape="1070.31,625.69 1070.21,623.35 1073.32,618.64 1079.76,613.76 1089.51,608.71"/>
    </edge>
    <edge id=":33_3" function="internal">
        <lane id=":33_3_0" index="0" speed="10.07" length="23.61" shape="1067.44,612.44 1069.64,614.16 1074.04,614.12 1080.67,612.30 1089.51,608.71"/>
    </edge>
    <edge id=":33_4" function="internal">
        <lane id=":33_4_0" index="0" speed="13.89" length="15.40" shape="1067.44,612.44 1073.36,626.66"/>
    </edge>
    <edge id=":34_0" function="internal">
        <lane id=":34_0_0" index="0" speed="13.89" length="10.80" shape="1104.96,710.68 1100.83,700.71"/>
    </edge>
    <edge id=":34_1" function="internal">
        <lane id=":34_1_0" index="0" speed="6.95" length="10.06" shape="1112.19,701.60 1109.56,703.19 1107.97,705.03 1107.43,707.13 1107.92,709.47"/>
    </edge>
    <edge id=":34_2" function="internal">
        <lane id=":34_2_0" index="0" speed="7.52" length="12.78" shape="1112.19,701.60 1108.03,703.15 1104.75,703.52 1102.35,702.70 1100.83,700.71"/>
    </edge>
    <edge id=":34_3" function="internal">
        <lane id=":34_3_0" index="0" speed="13.89" length="10.82" shape="1103.78,699.47 1107.92,709.47"/>
    </edge>
    <edge id=":34_4" function="internal">
        <lane id=":34_4_0" index="0" speed="3.65" length="1.44" shape="1103.78,699.47 1103.51,700.89"/>
    </edge>
    <edge id=":34_5" function="internal">
        <lane id=":34_5_0" index="0" speed="3.65" length="3.23" shape="1103.51,700.89 1102.92,701.57 1102.03,701.51 1100.83,700.71"/>
    </edge>
    <edge id=":35_0" function="internal">
        <lane id=":35_0_0" index="0" speed="13.89" length="8.28" shape="955.47,359.07 954.06,356.96 952.46,355.93 950.87,354.89 949.52,352.76"/>
        <lane id=":35_0_1" index="1" speed="13.89" length="8.28" shape="955.47,359.07 952.51,351.61"/>
        <lane id=":35_0_2" index="2" speed="13.89" length="8.28" shape="958.43,357.86 955.50,350.47"/>
    </edge>
    <edge id=":35_3" function="internal">
        <lane id=":35_3_0" index="0" speed="13.89" length="7.87" shape="958.49,349.33 961.39,356.64"/>
    </edge>
    <edge id=":36_0" function="internal">
        <lane id=":36_0_0" index="0" speed="7.52" length="11.85" shape="1151.30,245.76 1149.36,242.29 1147.28,240.08 1145.04,239.13 1142.66,239.44"/>
        <lane id=":36_0_1" index="1" speed="8.29" length="14.61" shape="1151.30,245.76 1148.79,241.01 1146.33,237.87 1143.90,236.35 1141.51,236.45"/>
    </edge>
    <edge id=":36_2" function="internal">
        <lane id=":36_2_0" index="0" speed="8.64" length="20.41" shape="1154.21,244.44 1151.79,237.61 1151.50,232.54 1153.35,229.22 1157.34,227.66"/>
        <lane id=":36_2_1" index="1" speed="7.30" length="14.23" shape="1157.12,243.12 1155.21,238.04 1154.68,234.30 1155.53,231.90 1157.77,230.83"/>
    </edge>
    <edge id=":36_4" function="internal">
        <lane id=":36_4_0" index="0" speed="13.89" length="19.21" shape="1138.12,227.55 1143.49,226.11 1147.45,226.64 1151.55,227.64 1157.34,227.66"/>
        <lane id=":36_4_1" index="1" speed="13.89" length="19.21" shape="1139.26,230.54 1144.43,229.19 1148.25,229.75 1152.20,230.79 1157.77,230.83"/>
    </edge>
    <edge id=":37_0" function="internal">
        <lane id=":37_0_0" index="0" speed="13.89" length="8.18" shape="992.14,282.55 989.73,283.11 988.21,284.07 986.69,285.01 984.28,285.52"/>
        <lane id=":37_0_1" index="1" speed="13.89" length="8.18" shape="992.14,282.55 989.76,282.61 988.13,282.47 986.50,282.31 984.11,282.32"/>
        <lane id=":37_0_2" index="2" speed="13.89" length="8.18" shape="991.91,279.36 989.55,279.42 987.93,279.27 986.31,279.12 983.95,279.13"/>
    </edge>
    <edge id=":38_0" function="internal">
        <lane id=":38_0_0" index="0" speed="13.89" length="8.27" shape="904.08,209.74 905.47,211.82 907.09,212.81 908.72,213.78 910.14,215.85"/>
        <lane id=":38_0_1" index="1" speed="13.89" length="8.27" shape="904.08,209.74 907.19,217.09"/>
        <lane id=":38_0_2" index="2" speed="13.89" length="8.27" shape="901.11,210.93 904.24,218.32"/>
    </edge>
    <edge id=":39_0" function="internal">
        <lane id=":39_0_0" index="0" allow="bus" speed="7.30" length="11.33" shape="1200.88,349.58 1199.44,347.54 1197.32,346.51 1194.50,346.49 1190.99,347.48"/>
    </edge>
    <edge id=":39_1" function="internal">
        <lane id=":39_1_0" index="0" speed="13.89" length="15.69" shape="1200.88,349.58 1199.18,346.59 1197.12,343.95 1194.82,340.85 1192.41,336.43"/>
    </edge>
    <edge id=":39_2" function="internal">
        <lane id=":39_2_0" index="0" speed="7.66" length="9.44" shape="1206.30,337.50 1202.49,338.65 1199.39,338.64 1197.28,337.59"/>
        <lane id=":39_2_1" index="1" speed="6.90" length="10.05" shape="1206.30,337.50 1203.78,338.11 1201.60,337.69 1199.75,336.25 1198.23,333.79"/>
    </edge>
    <edge id=":39_7" function="internal">
        <lane id=":39_7_0" index="0" speed="7.66" length="3.20" shape="1197.28,337.59 1197.00,337.46 1195.32,335.11"/>
    </edge>
    <edge id=":39_4" function="internal">
        <lane id=":39_4_0" index="0" speed="6.62" length="9.77" shape="1189.83,344.50 1191.98,343.22 1193.12,341.45 1193.27,339.19 1192.41,336.43"/>
        <lane id=":39_4_1" index="1" speed="7.40" length="12.49" shape="1189.83,344.50 1193.28,342.70 1195.34,340.54 1196.02,338.01 1195.32,335.11"/>
    </edge>
    <edge id=":39_6" function="internal">
        <lane id=":39_6_0" index="0" speed="8.65" length="16.34" shape="1189.83,344.50 1194.67,343.19 1198.62,343.39 1201.67,345.10 1203.82,348.32"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" speed="8.21" length="14.79" shape="361.26,1183.18 358.94,1178.72 356.42,1175.88 353.68,1174.67 350.74,1175.07"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" speed="13.89" length="28.82" shape="361.26,1183.18 359.41,1176.17 358.83,1169.04 358.24,1161.91 356.40,1154.89"/>
        <lane id=":4_1_1" index="1" speed="13.89" length="28.82" shape="364.21,1181.94 362.36,1174.93 361.78,1167.80 361.19,1160.67 359.35,1153.66"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" allow="bus" speed="11.47" length="8.73" shape="364.21,1181.94 363.45,1175.12 363.99,1173.33"/>
    </edge>
    <edge id=":4_15" function="internal">
        <lane id=":4_15_0" index="0" allow="bus" speed="11.47" length="20.95" shape="363.99,1173.33 365.68,1167.70 370.08,1161.12 375.78,1156.79"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" speed="8.73" length="16.76" shape="381.03,1168.46 375.45,1171.36 371.77,1174.16 369.99,1176.86 370.11,1179.47"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" speed="13.89" length="30.54" shape="379.72,1165.55 369.98,1169.41 361.76,1171.96 355.27,1173.68 350.74,1175.07"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" speed="10.71" length="13.97" shape="378.41,1162.63 371.11,1164.81 365.01,1164.24 364.82,1164.12"/>
        <lane id=":4_6_1" index="1" speed="9.64" length="6.44" shape="377.09,1159.71 371.19,1161.49 370.92,1161.47"/>
    </edge>
    <edge id=":4_16" function="internal">
        <lane id=":4_16_0" index="0" speed="10.71" length="12.78" shape="364.82,1164.12 360.10,1160.94 356.40,1154.89"/>
        <lane id=":4_16_1" index="0" speed="9.64" length="15.06" shape="370.92,1161.47 366.26,1161.07 362.31,1158.46 359.35,1153.66"/>
    </edge>
    <edge id=":4_8" function="internal">
        <lane id=":4_8_0" index="0" allow="bus" speed="7.37" length="12.17" shape="367.07,1150.42 368.95,1154.08 371.02,1156.36 373.30,1157.26 375.78,1156.79"/>
    </edge>
    <edge id=":4_9" function="internal">
        <lane id=":4_9_0" index="0" speed="13.89" length="29.39" shape="367.07,1150.42 368.60,1157.56 368.56,1164.96 368.54,1172.34 370.11,1179.47"/>
        <lane id=":4_9_1" index="1" speed="13.89" length="29.39" shape="364.12,1151.66 365.65,1158.80 365.61,1166.19 365.59,1173.58 367.16,1180.71"/>
    </edge>
    <edge id=":4_11" function="internal">
        <lane id=":4_11_0" index="0" speed="11.19" length="10.71" shape="364.12,1151.66 364.51,1158.10 362.91,1162.04"/>
    </edge>
    <edge id=":4_17" function="internal">
        <lane id=":4_17_0" index="0" speed="11.19" length="18.26" shape="362.91,1162.04 361.70,1165.01 356.76,1171.10 350.74,1175.07"/>
    </edge>
    <edge id=":4_12" function="internal">
        <lane id=":4_12_0" index="0" speed="8.24" length="15.28" shape="346.68,1164.87 351.74,1162.45 355.05,1159.98 356.60,1157.46 356.40,1154.89"/>
    </edge>
    <edge id=":4_13" function="internal">
        <lane id=":4_13_0" index="0" allow="bus" speed="13.89" length="30.03" shape="347.86,1167.84 375.78,1156.79"/>
    </edge>
    <edge id=":4_14" function="internal">
        <lane id=":4_14_0" index="0" speed="10.19" length="8.78" shape="349.04,1170.81 354.66,1169.63 357.60,1170.38"/>
    </edge>
    <edge id=":4_18" function="internal">
        <lane id=":4_18_0" index="0" speed="10.19" length="14.61" shape="357.60,1170.38 359.55,1170.88 363.72,1174.57 367.16,1180.71"/>
    </edge>
    <edge id=":40_0" function="internal">
        <lane id=":40_0_0" index="0" allow="bus" speed="13.89" length="11.06" shape="1278.11,530.01 1273.76,519.85"/>
    </edge>
    <edge id=":40_1" function="internal">
        <lane id=":40_1_0" index="0" allow="bus" speed="3.65" length="1.44" shape="1278.11,530.01 1278.38,528.59"/>
    </edge>
    <edge id=":40_4" function="internal">
        <lane id=":40_4_0" index="0" allow="bus" speed="3.65" length="3.23" shape="1278.38,528.59 1278.95,527.91 1279.85,527.96 1281.06,528.75"/>
    </edge>
    <edge id=":40_2" function="internal">
        <lane id=":40_2_0" index="0" speed="13.89" length="11.06" shape="1276.70,518.59 1281.06,528.75"/>
    </edge>
    <edge id=":40_3" function="internal">
        <lane id=":40_3_0" index="0" speed="7.26" length="11.64" shape="1270.86,527.18 1274.49,525.93 1277.40,525.78 1279.59,526.72 1281.06,528.75"/>
    </edge>
    <edge id=":42_0" function="internal">
        <lane id=":42_0_0" index="0" speed="6.45" length="9.03" shape="1314.07,613.86 1312.77,611.75 1311.10,610.58 1309.08,610.35 1306.71,611.07"/>
    </edge>
    <edge id=":42_1" function="internal">
        <lane id=":42_1_0" index="0" allow="bus" speed="13.89" length="11.19" shape="1314.07,613.86 1309.64,603.58"/>
    </edge>
    <edge id=":42_2" function="internal">
        <lane id=":42_2_0" index="0" speed="13.89" length="11.46" shape="1312.58,602.32 1314.24,604.92 1316.13,606.54 1318.09,608.30 1319.94,611.31"/>
        <lane id=":42_2_1" index="1" speed="13.89" length="11.46" shape="1312.58,602.32 1317.00,612.58"/>
    </edge>
    <edge id=":43_0" function="internal">
        <lane id=":43_0_0" index="0" speed="12.93" length="8.66" shape="1395.58,778.61 1385.97,777.34"/>
        <lane id=":43_0_1" index="1" speed="11.51" length="8.66" shape="1395.58,778.61 1393.43,777.88 1391.63,777.80 1390.13,777.45 1388.84,775.91"/>
    </edge>
    <edge id=":43_2" function="internal">
        <lane id=":43_2_0" index="0" speed="8.36" length="3.90" shape="1394.57,773.07 1395.10,774.08 1395.57,774.73 1396.19,775.24 1397.17,775.83"/>
    </edge>
    <edge id=":5_0" function="internal">
        <lane id=":5_0_0" index="0" speed="13.89" length="77.06" shape="226.54,790.91 258.50,861.03"/>
        <lane id=":5_0_1" index="1" speed="13.89" length="64.51" shape="223.60,792.16 250.59,850.75"/>
    </edge>
    <edge id=":5_2" function="internal">
        <lane id=":5_2_0" index="0" speed="13.89" length="76.89" shape="217.45,796.07 227.04,810.04 239.81,829.65 251.66,848.71 258.50,861.03"/>
        <lane id=":5_2_1" index="1" speed="13.89" length="63.78" shape="214.86,797.96 223.63,810.02 234.56,825.45 244.58,840.33 250.59,850.75"/>
    </edge>
    <edge id=":7_0" function="internal">
        <lane id=":7_0_0" index="0" speed="13.89" length="12.77" shape="304.00,991.16 303.29,987.60 302.52,985.22 301.46,982.94 299.87,979.65"/>
        <lane id=":7_0_1" index="1" speed="13.89" length="12.77" shape="307.16,990.70 306.41,986.86 305.60,984.30 304.47,981.83 302.76,978.29"/>
    </edge>
    <edge id=":7_2" function="internal">
        <lane id=":7_2_0" index="0" speed="8.13" length="11.21" shape="321.10,979.36 319.14,980.82 317.89,982.95 317.36,985.74 317.56,989.19"/>
    </edge>
    <edge id=":7_3" function="internal">
        <lane id=":7_3_0" index="0" speed="6.55" length="9.22" shape="312.03,973.96 313.42,976.02 315.16,977.13 317.25,977.28 319.70,976.48"/>
    </edge>
    <edge id=":7_4" function="internal">
        <lane id=":7_4_0" index="0" speed="13.89" length="15.85" shape="312.03,973.96 314.20,978.30 315.66,981.31 316.69,984.46 317.56,989.19"/>
        <lane id=":7_4_1" index="1" speed="13.89" length="15.85" shape="309.13,975.32 311.18,979.40 312.58,982.23 313.56,985.19 314.39,989.65"/>
    </edge>
    <edge id=":9_0" function="internal">
        <lane id=":9_0_0" index="0" speed="3.18" length="2.97" shape="865.05,959.59 862.36,960.86"/>
    </edge>
    <edge id=":9_1" function="internal">
        <lane id=":9_1_0" index="0" allow="bus" speed="8.03" length="13.85" shape="865.05,959.59 863.87,959.03 861.29,959.37 857.32,960.62 851.94,962.76"/>
    </edge>
    <edge id=":9_2" function="internal">
        <lane id=":9_2_0" index="0" speed="11.20" length="28.53" shape="865.05,959.59 860.34,951.87 855.10,947.23 849.32,945.67 843.00,947.18"/>
    </edge>
    <edge id=":9_3" function="internal">
        <lane id=":9_3_0" index="0" speed="13.89" length="34.93" shape="865.05,959.59 862.62,953.18 859.24,943.12 855.86,933.07 853.46,926.64"/>
    </edge>
    <edge id=":9_4" function="internal">
        <lane id=":9_4_0" index="0" speed="11.02" length="27.77" shape="865.05,959.59 861.08,949.94 859.44,942.48 860.14,937.18 863.18,934.06"/>
    </edge>
    <edge id=":9_5" function="internal">
        <lane id=":9_5_0" index="0" speed="3.81" length="2.00" shape="865.05,959.59 865.28,957.97 865.51,957.68"/>
    </edge>
    <edge id=":9_20" function="internal">
        <lane id=":9_20_0" index="0" speed="3.81" length="3.31" shape="865.51,957.68 865.91,957.17 866.93,957.19 868.33,958.03"/>
    </edge>
    <edge id=":9_6" function="internal">
        <lane id=":9_6_0" index="0" speed="9.34" length="19.63" shape="865.96,939.82 864.20,941.89 864.00,945.61 865.38,950.99 868.33,958.03"/>
    </edge>
    <edge id=":9_7" function="internal">
        <lane id=":9_7_0" index="0" speed="10.32" length="24.06" shape="865.96,939.82 861.62,943.13 859.58,947.73 859.82,953.65 862.36,960.86"/>
    </edge>
    <edge id=":9_8" function="internal">
        <lane id=":9_8_0" index="0" allow="bus" speed="13.89" length="27.62" shape="865.96,939.82 861.27,944.69 859.03,951.45 856.75,958.13 851.94,962.76"/>
    </edge>
    <edge id=":9_9" function="internal">
        <lane id=":9_9_0" index="0" speed="13.89" length="23.90" shape="865.96,939.82 844.34,950.08"/>
        <lane id=":9_9_1" index="1" speed="13.89" length="23.90" shape="864.57,936.94 843.00,947.18"/>
    </edge>
    <edge id=":9_11" function="internal">
        <lane id=":9_11_0" index="0" speed="8.55" length="16.51" shape="864.57,936.94 861.95,937.23 859.23,935.61 856.40,932.08 853.46,926.64"/>
    </edge>
    <edge id=":9_12" function="internal">
        <lane id=":9_12_0" index="0" speed="9.75" length="21.61" shape="840.31,941.38 847.31,937.59 851.83,933.87 853.88,930.22 853.46,926.64"/>
    </edge>
    <edge id=":9_13" function="internal">
        <lane id=":9_13_0" index="0" speed="13.89" length="23.78" shape="840.31,941.38 861.79,931.18"/>
    </edge>
    <edge id=":9_14" function="internal">
        <lane id=":9_14_0" index="0" speed="12.17" length="33.99" shape="841.65,944.28 849.51,942.27 856.58,943.89 862.85,949.14 868.33,958.03"/>
    </edge>
    <edge id=":9_15" function="internal">
        <lane id=":9_15_0" index="0" speed="11.31" length="29.30" shape="841.65,944.28 846.94,943.47 852.15,945.96 857.29,951.76 862.36,960.86"/>
    </edge>
    <edge id=":9_16" function="internal">
        <lane id=":9_16_0" index="0" allow="bus" speed="6.25" length="17.97" shape="841.65,944.28 846.75,961.51"/>
    </edge>
    <edge id=":9_17" function="internal">
        <lane id=":9_17_0" index="0" speed="9.58" length="20.54" shape="858.37,962.76 854.65,956.09 851.08,951.76 847.64,949.76 844.34,950.08"/>
    </edge>
    <edge id=":9_18" function="internal">
        <lane id=":9_18_0" index="0" speed="13.89" length="36.49" shape="858.37,962.76 856.98,955.85 855.89,944.71 854.81,933.56 853.46,926.64"/>
    </edge>
    <edge id=":9_19" function="internal">
        <lane id=":9_19_0" index="0" speed="11.94" length="32.90" shape="858.37,962.76 854.80,952.95 854.40,944.89 857.20,938.60 863.18,934.06"/>
    </edge>
    <edge id=":a9_0" function="internal">
        <lane id=":a9_0_0" index="0" allow="bus" speed="6.94" length="2.19" shape="815.39,978.40 814.49,978.76 813.83,978.90 813.16,978.85 812.22,978.61"/>
        <lane id=":a9_0_1" index="1" allow="bus" speed="4.36" length="2.19" shape="814.13,975.46 813.83,975.58 813.61,975.62 813.39,975.61 813.08,975.53"/>
    </edge>
    <edge id=":m0_0" function="internal">
        <lane id=":m0_0_0" index="0" speed="8.44" length="7.55" shape="383.16,441.63 380.99,440.43 379.10,439.70 377.46,439.42 376.09,439.61"/>
    </edge>
    <edge id=":m0_1" function="internal">
        <lane id=":m0_1_0" index="0" speed="13.89" length="8.06" shape="383.71,437.17 376.09,439.61"/>
        <lane id=":m0_1_1" index="1" speed="13.89" length="8.06" shape="382.74,434.12 375.06,436.58"/>
        <lane id=":m0_1_2" index="2" speed="13.89" length="8.06" shape="381.76,431.08 374.03,433.55"/>
    </edge>

    <edge id="10" from="4" to="10-end" priority="-1" spreadType="center" shape="350.74,1175.07 297.65,1196.22 144.76,1263.77">
        <lane id="10_0" index="0" speed="13.89" length="224.30" shape="350.74,1175.07 297.65,1196.22 144.76,1263.77"/>
    </edge>
    <edge id="100" from="13" to="14" priority="-1" spreadType="center" shape="234.79,1215.99 309.29,1181.78">
        <lane id="100_0" index="0" speed="13.89" length="78.27" shape="234.12,1214.54 305.26,1181.87"/>
        <lane id="100_1" index="1" speed="13.89" length="78.27" shape="235.46,1217.44 306.59,1184.78"/>
    </edge>
    <edge id="101" from="9" to="27" priority="-1">
        <lane id="101_0" index="0" speed="13.89" length="93.10" shape="861.79,931.18 945.62,890.68"/>
        <lane id="101_1" index="1" speed="13.89" length="93.10" shape="863.18,934.06 947.01,893.56"/>
    </edge>
    <edge id="11[0]" from="12" to="10" priority="-1">
        <lane id="11[0]_0" index="0" speed="13.89" length="90.93" shape="698.48,1008.01 780.66,969.09"/>
        <lane id="11[0]_1" index="1" speed="13.89" length="90.93" shape="699.85,1010.90 782.03,971.98"/>
    </edge>
    <edge id="11[1][1]" from="10" to="9" priority="-1">
        <lane id="11[1][1]_0" index="0" speed="13.89" length="42.41" shape="801.83,959.21 840.31,941.38"/>
        <lane id="11[1][1]_1" index="1" speed="13.89" length="42.41" shape="803.18,962.12 841.65,944.28"/>
    </edge>
    <edge id="12" from="12-begin" to="15" priority="-1">
        <lane id="12_0" index="0" speed="13.89" length="505.81" shape="1830.97,503.00 1368.94,708.76"/>
        <lane id="12_1" index="1" speed="13.89" length="505.81" shape="1829.67,500.07 1367.61,705.84"/>
        <lane id="12_2" index="2" speed="13.89" length="505.81" shape="1828.37,497.15 1366.29,702.93"/>
    </edge>
    <edge id="13[0]" from="16-begin" to="17" priority="-1" spreadType="center" shape="137.70,650.37 190.77,729.94">
        <lane id="13[0]_0" index="0" speed="13.89" length="95.64" shape="139.03,649.48 192.10,729.05"/>
        <lane id="13[0]_1" index="1" speed="13.89" length="95.64" shape="136.37,651.26 189.44,730.83"/>
    </edge>
    <edge id="13[1]" from="17" to="5" priority="-1" spreadType="center">
        <lane id="13[1]_0" index="0" speed="13.89" length="42.34" shape="210.04,751.92 226.54,790.91"/>
        <lane id="13[1]_1" index="1" speed="13.89" length="42.34" shape="207.09,753.17 223.60,792.16"/>
    </edge>
    <edge id="14" from="17" to="18" priority="-1">
        <lane id="14_0" index="0" speed="13.89" length="316.83" shape="211.74,741.65 503.04,617.07"/>
    </edge>
    <edge id="15" from="18" to="17" priority="-1">
        <lane id="15_0" index="0" speed="13.89" length="316.83" shape="504.30,620.01 212.99,744.59"/>
    </edge>
    <edge id="16[0]" from="12" to="19" priority="-1">
        <lane id="16[0]_0" index="0" speed="13.89" length="187.21" shape="688.17,1006.55 612.59,835.28"/>
    </edge>
    <edge id="16[1]" from="19" to="18" priority="-1">
        <lane id="16[1]_0" index="0" speed="13.89" length="220.36" shape="606.67,822.13 514.79,621.84"/>
    </edge>
    <edge id="17[0]" from="18" to="19" priority="-1">
        <lane id="17[0]_0" index="0" speed="13.89" length="220.36" shape="517.69,620.50 609.58,820.79"/>
    </edge>
    <edge id="17[1]" from="19" to="12" priority="-1">
        <lane id="17[1]_0" index="0" speed="13.89" length="187.21" shape="615.52,833.99 691.10,1005.26"/>
    </edge>
    <edge id="18" from="18" to="20" priority="-1" spreadType="center" shape="505.80,609.64 472.89,539.61 453.31,497.26 444.11,482.95 439.19,476.60">
        <lane id="18_0" index="0" speed="13.89" length="144.79" shape="505.80,609.64 472.89,539.61 453.31,497.26 444.11,482.95 441.82,479.99"/>
    </edge>
    <edge id="1[0]" from="1-begin" to="0" priority="-1" spreadType="center" shape="0.00,487.67 118.54,498.69 171.35,490.57 403.54,412.47">
        <lane id="1[0]_0" index="0" speed="13.89" length="403.96" shape="0.30,484.48 118.44,495.47 170.59,487.45 389.77,413.72"/>
        <lane id="1[0]_1" index="1" speed="13.89" length="403.96" shape="-0.00,487.67 118.54,498.69 171.35,490.57 390.75,416.77"/>
        <lane id="1[0]_2" index="2" speed="13.89" length="403.96" shape="-0.30,490.86 118.64,501.91 172.11,493.69 391.72,419.82"/>
    </edge>
    <edge id="1[1]" from="3" to="1" priority="-1" spreadType="center" shape="403.54,415.47 681.38,312.90 763.12,291.44 801.97,284.05 841.15,277.66 884.47,275.05 904.41,274.38 913.86,274.25">
        <lane id="1[1]_0" index="0" speed="13.89" length="482.70" shape="448.04,395.63 680.42,309.84 762.41,288.32 801.41,280.90 840.80,274.48 884.32,271.85 904.33,271.18 912.37,271.07"/>
        <lane id="1[1]_1" index="1" speed="13.89" length="482.70" shape="449.15,398.63 681.38,312.90 763.12,291.44 801.97,284.05 841.15,277.66 884.47,275.05 904.41,274.38 912.45,274.27"/>
        <lane id="1[1]_2" index="2" speed="13.89" length="482.70" shape="450.26,401.64 682.34,315.96 763.83,294.56 802.53,287.20 841.50,280.84 884.62,278.25 904.49,277.58 912.53,277.47"/>
    </edge>
    <edge id="20+19a" from="20" to="0" priority="-1" spreadType="center">
        <lane id="20+19a_0" index="0" speed="13.89" length="31.80" shape="431.00,465.74 415.06,438.40"/>
        <lane id="20+19a_1" index="1" speed="13.89" length="31.80" shape="433.77,464.13 417.67,436.52"/>
    </edge>
    <edge id="20+19b" from="20" to="m0" priority="-1" spreadType="center">
        <lane id="20+19b_0" index="0" speed="13.89" length="52.15" shape="427.40,469.24 383.16,441.63"/>
    </edge>
    <edge id="20000+35[1][1][1][0]" from="30" to="31" priority="-1">
        <lane id="20000+35[1][1][1][0]_0" index="0" allow="bus" speed="13.89" length="29.41" shape="1380.90,689.19 1407.76,677.24"/>
        <lane id="20000+35[1][1][1][0]_1" index="1" allow="bus" speed="13.89" length="29.41" shape="1382.20,692.12 1409.06,680.16"/>
    </edge>
    <edge id="21" from="0" to="21-end" priority="-1" spreadType="center" shape="384.14,397.10 380.09,392.92 374.04,386.79 363.85,380.81 353.45,381.26 340.43,383.56 300.74,391.00">
        <lane id="21_0" index="0" speed="13.89" length="90.26" shape="382.99,398.21 378.95,394.04 373.05,388.06 363.45,382.43 353.62,382.85 340.72,385.13 301.03,392.57"/>
        <lane id="21_1" index="1" speed="13.89" length="90.26" shape="385.29,395.99 381.23,391.80 375.03,385.52 364.25,379.19 353.28,379.67 340.14,381.99 300.45,389.43"/>
    </edge>
    <edge id="22[0]" from="22-begin" to="21" priority="-1" spreadType="center" shape="200.42,402.73 305.41,379.64 335.51,373.29 358.45,370.21">
        <lane id="22[0]_0" index="0" speed="13.89" length="161.30" shape="200.08,401.17 305.07,378.08 335.24,371.71 358.13,368.64"/>
        <lane id="22[0]_1" index="1" speed="13.89" length="161.30" shape="200.76,404.29 305.75,381.20 335.78,374.87 358.56,371.81"/>
    </edge>
    <edge id="22[1]" from="21" to="0" priority="-1" spreadType="center" shape="358.98,370.19 368.96,371.72 378.35,375.02 392.81,382.89">
        <lane id="22[1]_0" index="0" speed="13.89" length="40.60" shape="359.50,368.65 369.35,370.16 379.00,373.55 397.85,383.81"/>
        <lane id="22[1]_1" index="1" speed="13.89" length="40.60" shape="359.01,371.81 368.57,373.28 377.70,376.49 395.45,386.15"/>
    </edge>
    <edge id="23" from="22" to="18" priority="-1" spreadType="center" shape="447.63,462.96 451.94,472.71 461.02,493.79 481.14,538.67 486.29,551.30 511.03,603.50">
        <lane id="23_0" index="0" speed="13.89" length="155.55" shape="449.90,464.13 453.41,472.07 462.48,493.15 482.61,538.04 487.75,550.65 513.91,605.83"/>
        <lane id="23_1" index="1" speed="13.89" length="155.55" shape="446.97,465.43 450.47,473.35 459.56,494.43 479.67,539.30 484.83,551.95 511.01,607.19"/>
    </edge>
    <edge id="24" from="3" to="22" priority="-1" spreadType="center" shape="445.34,415.87 443.31,429.32 444.05,439.98 445.47,449.05">
        <lane id="24_0" index="0" speed="13.89" length="24.13" shape="445.84,423.27 444.92,429.38 445.64,439.80 446.73,446.73"/>
        <lane id="24_1" index="1" speed="13.89" length="24.13" shape="442.68,422.79 441.70,429.26 442.46,440.16 443.56,447.22"/>
    </edge>
    <edge id="25" from="0" to="22" priority="-1" spreadType="center" shape="423.26,425.26 433.41,439.22 439.76,451.15">
        <lane id="25_0" index="0" speed="13.89" length="22.66" shape="427.99,429.04 434.77,438.37 440.10,448.38"/>
        <lane id="25_1" index="1" speed="13.89" length="22.66" shape="425.39,430.92 432.05,440.07 437.27,449.88"/>
    </edge>
    <edge id="26" from="23" to="26.-170" priority="-1">
        <lane id="26_0" index="0" speed="13.89" length="127.46" shape="794.81,506.87 676.48,554.25"/>
        <lane id="26_1" index="1" speed="13.89" length="127.46" shape="793.62,503.90 675.29,551.28"/>
    </edge>
    <edge id="26.-170" from="26.-170" to="18" priority="-1">
        <lane id="26.-170_0" index="0" speed="13.89" length="156.22" shape="667.87,554.26 522.85,612.33"/>
    </edge>
    <edge id="27" from="18" to="23" priority="-1">
        <lane id="27_0" index="0" allow="bus" speed="13.89" length="291.67" shape="521.66,609.36 792.43,500.93"/>
    </edge>
    <edge id="28" from="7" to="24" priority="-1" shape="317.22,979.47 477.90,901.09 484.66,886.68">
        <lane id="28_0" index="0" speed="13.89" length="188.87" shape="319.70,976.48 476.69,899.90 482.72,887.05"/>
    </edge>
    <edge id="28a" from="24" to="19" priority="-1">
        <lane id="28a_0" index="0" speed="13.89" length="130.99" shape="485.04,884.74 603.86,829.60"/>
    </edge>
    <edge id="29[0]" from="19" to="24" priority="-1">
        <lane id="29[0]_0" index="0" speed="13.89" length="130.99" shape="605.21,832.50 486.39,887.64"/>
    </edge>
    <edge id="29[1]" from="24" to="7" priority="-1" shape="484.66,886.68 477.90,901.09 317.22,979.47">
        <lane id="29[1]_0" index="0" speed="13.89" length="191.12" shape="485.61,888.41 479.11,902.28 321.10,979.36"/>
    </edge>
    <edge id="2[0]" from="1" to="2" priority="-1" spreadType="center" shape="933.45,285.83 849.67,287.91 807.20,294.88 724.84,312.61">
        <lane id="2[0]_0" index="0" speed="13.89" length="178.64" shape="912.83,289.54 849.97,291.10 807.80,298.02 736.99,313.27"/>
        <lane id="2[0]_1" index="1" speed="13.89" length="178.64" shape="912.75,286.34 849.67,287.91 807.20,294.88 736.32,310.14"/>
        <lane id="2[0]_2" index="2" speed="13.89" length="178.64" shape="912.67,283.14 849.37,284.72 806.60,291.74 735.65,307.01"/>
    </edge>
    <edge id="2[1][0]" from="2" to="3" priority="-1" spreadType="center" shape="724.84,312.61 453.17,412.06">
        <lane id="2[1][0]_0" index="0" speed="13.89" length="284.76" shape="722.50,316.88 455.10,414.76"/>
        <lane id="2[1][0]_1" index="1" speed="13.89" length="284.76" shape="721.40,313.87 453.99,411.76"/>
        <lane id="2[1][0]_2" index="2" speed="13.89" length="284.76" shape="720.30,310.87 452.88,408.76"/>
    </edge>
    <edge id="2[1][1][0]" from="3" to="0" priority="-1" shape="448.17,407.97 430.18,413.74">
        <lane id="2[1][1][0]_0" index="0" speed="13.89" length="0.20" shape="439.13,419.27 438.94,419.33"/>
        <lane id="2[1][1][0]_1" index="1" speed="13.89" length="0.20" shape="438.23,416.20 438.04,416.26"/>
        <lane id="2[1][1][0]_2" index="2" speed="13.89" length="0.20" shape="437.32,413.13 437.13,413.19"/>
    </edge>
    <edge id="2[1][1][1]" from="0" to="m0" priority="-1" spreadType="center" shape="403.54,427.47 375.06,436.58">
        <lane id="2[1][1][1]_0" index="0" speed="13.89" length="12.92" shape="396.02,433.24 383.71,437.17"/>
        <lane id="2[1][1][1]_1" index="1" speed="13.89" length="12.92" shape="395.04,430.19 382.74,434.12"/>
        <lane id="2[1][1][1]_2" index="2" speed="13.89" length="12.92" shape="394.07,427.14 381.76,431.08"/>
    </edge>
    <edge id="2[1][1][1]b" from="m0" to="2-end" priority="-1" spreadType="center" shape="375.06,436.58 198.60,496.25 182.28,502.63 166.66,514.70 149.63,542.38 131.89,609.79">
        <lane id="2[1][1][1]b_0" index="0" speed="13.89" length="325.74" shape="376.09,439.61 199.70,499.26 183.87,505.44 169.08,516.87 152.60,543.65 134.98,610.60"/>
        <lane id="2[1][1][1]b_1" index="1" speed="13.89" length="325.74" shape="375.06,436.58 198.60,496.25 182.28,502.63 166.66,514.70 149.63,542.38 131.89,609.79"/>
        <lane id="2[1][1][1]b_2" index="2" speed="13.89" length="325.74" shape="374.03,433.55 197.50,493.24 180.69,499.82 164.24,512.53 146.66,541.11 128.80,608.98"/>
    </edge>
    <edge id="30" from="19" to="26" priority="-1">
        <lane id="30_0" index="0" speed="13.89" length="97.00" shape="617.22,823.84 707.32,787.91"/>
    </edge>
    <edge id="31" from="26" to="10" priority="-1">
        <lane id="31_0" index="0" speed="13.89" length="180.06" shape="718.63,793.29 786.41,960.11"/>
    </edge>
    <edge id="33" from="10" to="26" priority="-1">
        <lane id="33_0" index="0" speed="13.89" length="180.06" shape="783.44,961.32 715.67,794.50"/>
    </edge>
    <edge id="34[0]" from="27" to="28" priority="-1" spreadType="center">
        <lane id="34[0]_0" index="0" speed="13.89" length="184.21" shape="948.38,883.55 879.92,712.53"/>
    </edge>
    <edge id="34[1][0]" from="28" to="23" priority="-1" spreadType="center">
        <lane id="34[1][0]_0" index="0" speed="13.89" length="205.74" shape="875.85,702.06 803.33,509.52"/>
    </edge>
    <edge id="34[1][1]" from="23" to="2" priority="-1" spreadType="center" shape="798.16,500.34 727.34,313.18">
        <lane id="34[1][1]_0" index="0" speed="13.89" length="184.36" shape="795.59,493.54 730.35,321.11"/>
    </edge>
    <edge id="34[1][2]" from="2" to="23" priority="-1">
        <lane id="34[1][2]_0" index="0" speed="13.89" length="184.36" shape="733.34,319.98 798.58,492.41"/>
    </edge>
    <edge id="35[0]" from="27" to="29" priority="-1">
        <lane id="35[0]_0" index="0" allow="bus" speed="13.89" length="199.77" shape="956.42,889.06 1136.98,803.56"/>
    </edge>
    <edge id="35[1][0]" from="29" to="15" priority="-1">
        <lane id="35[1][0]_0" index="0" allow="bus" speed="13.89" length="215.10" shape="1150.03,797.52 1345.89,708.59"/>
    </edge>
    <edge id="35[1][1][0]" from="15" to="30" priority="-1">
        <lane id="35[1][1][0]_0" index="0" allow="bus" speed="13.89" length="10.97" shape="1364.92,699.94 1374.91,695.39"/>
    </edge>
    <edge id="35[1][1][1][1]" from="31" to="35-end" priority="-1">
        <lane id="35[1][1][1][1]_0" index="0" allow="bus" speed="13.89" length="258.67" shape="1416.37,676.91 1652.61,571.54"/>
    </edge>
    <edge id="36" from="23" to="32" priority="-1">
        <lane id="36_0" index="0" speed="13.89" length="184.77" shape="805.80,495.59 977.45,427.23"/>
    </edge>
    <edge id="37" from="32" to="23" priority="1">
        <lane id="37_0" index="0" speed="13.89" length="184.77" shape="978.64,430.20 806.98,498.56"/>
    </edge>
    <edge id="38[0]" from="1" to="35" priority="-1">
        <lane id="38[0]_0" index="0" speed="13.89" length="59.42" shape="937.27,293.83 958.49,349.33"/>
    </edge>
    <edge id="38[0]a" from="35" to="32" priority="20">
        <lane id="38[0]a_0" index="0" speed="13.89" length="65.83" shape="961.39,356.64 986.45,417.51"/>
    </edge>
    <edge id="38[1][0]" from="32" to="33" priority="20">
        <lane id="38[1][0]_0" index="0" speed="13.89" length="196.54" shape="992.01,430.95 1067.44,612.44"/>
    </edge>
    <edge id="38[1][1]" from="33" to="34" priority="-1">
        <lane id="38[1][1]_0" index="0" speed="13.89" length="78.91" shape="1073.36,626.66 1103.78,699.47"/>
    </edge>
    <edge id="38[1][1]a" from="34" to="29" priority="-1">
        <lane id="38[1][1]a_0" index="0" speed="13.89" length="91.98" shape="1107.92,709.47 1142.73,794.62"/>
    </edge>
    <edge id="39[0]" from="29" to="34" priority="-1">
        <lane id="39[0]_0" index="0" speed="13.89" length="91.98" shape="1139.77,795.83 1104.96,710.68"/>
    </edge>
    <edge id="39[1][0]" from="34" to="33" priority="-1">
        <lane id="39[1][0]_0" index="0" speed="13.89" length="78.91" shape="1100.83,700.71 1070.41,627.89"/>
    </edge>
    <edge id="39[1][1][0]" from="33" to="32" priority="20">
        <lane id="39[1][1][0]_0" index="0" speed="13.89" length="196.54" shape="1064.49,613.67 989.05,432.18"/>
    </edge>
    <edge id="39[1][1][1]" from="32" to="35" priority="20">
        <lane id="39[1][1][1]_0" index="0" speed="13.89" length="65.83" shape="980.53,419.95 955.47,359.07"/>
        <lane id="39[1][1][1]_1" index="1" speed="13.89" length="65.83" shape="983.49,418.73 958.43,357.86"/>
    </edge>
    <edge id="3[0]" from="m34" to="4" priority="-1">
        <lane id="3[0]_0" index="0" speed="13.89" length="171.54" shape="427.58,1341.39 361.26,1183.18"/>
        <lane id="3[0]_1" index="1" speed="13.89" length="171.54" shape="430.53,1340.15 364.21,1181.94"/>
    </edge>
    <edge id="3[1]" from="4" to="7" priority="-1" shape="366.25,1165.98 319.63,1054.82 308.78,990.66">
        <lane id="3[1]_0" index="0" speed="13.89" length="172.58" shape="356.40,1154.89 314.99,1056.17 304.00,991.16"/>
        <lane id="3[1]_1" index="1" speed="13.89" length="172.58" shape="359.35,1153.66 318.08,1055.27 307.16,990.70"/>
    </edge>
    <edge id="3[1]b" from="7" to="3-end" priority="-1" spreadType="center" shape="306.78,990.66 292.84,960.84 249.47,866.95 235.46,834.42 224.17,819.96 185.61,773.13">
        <lane id="3[1]b_0" index="0" speed="13.89" length="239.77" shape="299.87,979.65 291.39,961.51 248.01,867.60 234.07,835.24 222.92,820.96 183.16,772.67"/>
        <lane id="3[1]b_1" index="1" speed="13.89" length="239.77" shape="302.76,978.29 294.29,960.17 250.93,866.30 236.85,833.60 225.42,818.96 185.63,770.64"/>
    </edge>
    <edge id="40[0]" from="1" to="36" priority="-1" spreadType="center" shape="937.36,273.18 998.89,272.08 1031.47,267.29 1066.37,259.54 1109.09,244.22 1119.53,239.02 1136.34,230.08 1142.85,227.21">
        <lane id="40[0]_0" index="0" speed="13.89" length="205.19" shape="941.01,271.51 998.76,270.48 1031.18,265.72 1065.92,258.00 1108.46,242.75 1118.80,237.60 1135.64,228.64 1138.12,227.55"/>
        <lane id="40[0]_1" index="1" speed="13.89" length="205.19" shape="941.07,274.71 999.02,273.68 1031.76,268.86 1066.82,261.08 1109.72,245.69 1120.26,240.44 1137.04,231.52 1139.26,230.54"/>
    </edge>
    <edge id="40[1]" from="36" to="40-end" priority="-1" spreadType="center" shape="1152.00,230.00 1174.00,227.00 1262.81,249.60 1299.62,253.66 1348.83,252.76 1528.99,247.10 1651.88,243.52">
        <lane id="40[1]_0" index="0" speed="13.89" length="497.68" shape="1157.34,227.66 1174.09,225.37 1263.10,248.02 1299.69,252.06 1348.79,251.16 1528.94,245.50 1651.83,241.92"/>
        <lane id="40[1]_1" index="1" speed="13.89" length="497.68" shape="1157.77,230.83 1173.91,228.63 1262.52,251.18 1299.55,255.26 1348.87,254.36 1529.04,248.70 1651.93,245.12"/>
    </edge>
    <edge id="41" from="36" to="37" priority="-1" spreadType="center" shape="1142.91,237.63 1133.56,241.20 1118.47,248.67 1106.27,254.04 1085.03,262.12 1070.31,267.48 1053.89,272.13 1029.41,276.33 998.49,280.50 991.02,281.03">
        <lane id="41_0" index="0" speed="13.89" length="157.27" shape="1142.66,239.44 1134.20,242.67 1119.15,250.12 1106.88,255.52 1085.59,263.62 1070.80,269.00 1054.24,273.69 1029.65,277.91 998.65,282.09 992.14,282.55"/>
        <lane id="41_1" index="1" speed="13.89" length="157.27" shape="1141.51,236.45 1132.92,239.73 1117.79,247.22 1105.66,252.56 1084.47,260.62 1069.82,265.96 1053.54,270.57 1029.17,274.75 998.33,278.91 991.91,279.36"/>
    </edge>
    <edge id="42" from="37" to="1" priority="-1" spreadType="center" shape="985.13,282.27 944.08,284.37">
        <lane id="42_0" index="0" speed="13.89" length="42.93" shape="984.28,285.52 941.30,287.72"/>
        <lane id="42_1" index="1" speed="13.89" length="42.93" shape="984.11,282.32 941.24,284.52"/>
        <lane id="42_2" index="2" speed="13.89" length="42.93" shape="983.95,279.13 941.18,281.31"/>
    </edge>
    <edge id="43" from="43-begin" to="38" priority="-1" spreadType="center" shape="817.58,0.00 832.58,35.16 903.09,211.58">
        <lane id="43_0" index="0" speed="13.89" length="226.87" shape="819.05,-0.63 834.06,34.55 904.08,209.74"/>
        <lane id="43_1" index="1" speed="13.89" length="226.87" shape="816.11,0.63 831.10,35.77 901.11,210.93"/>
    </edge>
    <edge id="44" from="1" to="44-end" priority="-1" spreadType="center" shape="918.00,265.18 896.84,215.61 870.69,150.58">
        <lane id="44_0" index="0" speed="13.89" length="123.23" shape="916.23,265.11 895.36,216.22 869.21,151.18"/>
        <lane id="44_1" index="1" speed="13.89" length="123.23" shape="919.17,263.85 898.32,215.00 872.17,149.98"/>
    </edge>
    <edge id="45" from="35" to="1" priority="-1">
        <lane id="45_0" index="0" speed="13.89" length="59.42" shape="949.52,352.76 928.30,297.26"/>
        <lane id="45_1" index="1" speed="13.89" length="59.42" shape="952.51,351.61 931.29,296.12"/>
        <lane id="45_2" index="2" speed="13.89" length="59.42" shape="955.50,350.47 934.28,294.97"/>
    </edge>
    <edge id="46" from="32" to="39" priority="-1">
        <lane id="46_0" index="0" speed="13.89" length="210.19" shape="993.94,420.72 1189.83,344.50"/>
    </edge>
    <edge id="47" from="39" to="32" priority="-1">
        <lane id="47_0" index="0" allow="bus" speed="13.89" length="210.19" shape="1190.99,347.48 995.10,423.70"/>
    </edge>
    <edge id="48" from="39" to="36" priority="-1" spreadType="center" shape="1195.32,335.11 1154.21,244.44">
        <lane id="48_0" index="0" speed="13.89" length="99.55" shape="1192.41,336.43 1151.30,245.76"/>
        <lane id="48_1" index="1" speed="13.89" length="99.55" shape="1195.32,335.11 1154.21,244.44"/>
        <lane id="48_2" index="2" speed="13.89" length="99.55" shape="1198.23,333.79 1157.12,243.12"/>
    </edge>
    <edge id="49[0]" from="39" to="40" priority="-1">
        <lane id="49[0]_0" index="0" speed="13.89" length="185.21" shape="1203.82,348.32 1276.70,518.59"/>
    </edge>
    <edge id="49[1]" from="40" to="42" priority="-1">
        <lane id="49[1]_0" index="0" speed="13.89" length="80.04" shape="1281.06,528.75 1312.58,602.32"/>
    </edge>
    <edge id="4[0]" from="5" to="7" priority="-1" spreadType="center" shape="236.23,810.81 230.04,809.84 243.51,830.27 257.85,863.56 305.22,963.34">
        <lane id="4[0]_0" index="0" speed="13.89" length="131.31" shape="258.50,861.03 259.31,862.90 312.03,973.96"/>
        <lane id="4[0]_1" index="1" speed="13.89" length="131.31" shape="250.59,850.75 256.39,864.22 309.13,975.32"/>
    </edge>
    <edge id="4[1][1][0]" from="7" to="4" priority="-1" shape="312.60,988.46 322.00,1053.00 368.25,1165.98">
        <lane id="4[1][1][0]_0" index="0" speed="13.89" length="170.25" shape="317.56,989.19 326.67,1051.73 367.07,1150.42"/>
        <lane id="4[1][1][0]_1" index="1" speed="13.89" length="170.25" shape="314.39,989.65 323.56,1052.58 364.12,1151.66"/>
    </edge>
    <edge id="4[1][1][1]" from="4" to="m34" priority="-1">
        <lane id="4[1][1][1]_0" index="0" speed="13.89" length="171.54" shape="370.11,1179.47 436.44,1337.67"/>
        <lane id="4[1][1][1]_1" index="1" speed="13.89" length="171.54" shape="367.16,1180.71 433.49,1338.91"/>
    </edge>
    <edge id="50[0]" from="15" to="42" priority="-1">
        <lane id="50[0]_0" index="0" speed="13.89" length="93.69" shape="1351.44,699.78 1314.07,613.86"/>
    </edge>
    <edge id="50[1]" from="42" to="40" priority="-1">
        <lane id="50[1]_0" index="0" allow="bus" speed="13.89" length="80.04" shape="1309.64,603.58 1278.11,530.01"/>
    </edge>
    <edge id="50[1]a" from="40" to="39" priority="-1">
        <lane id="50[1]a_0" index="0" speed="13.89" length="185.21" shape="1273.76,519.85 1200.88,349.58"/>
    </edge>
    <edge id="51" from="43" to="15" priority="-1">
        <lane id="51_0" index="0" speed="13.89" length="63.57" shape="1385.97,777.34 1357.69,720.40"/>
        <lane id="51_1" index="1" speed="13.89" length="63.57" shape="1388.84,775.91 1360.56,718.98"/>
    </edge>
    <edge id="52" from="52-begin" to="43" priority="-1" shape="1634.17,824.33 1599.62,801.06 1491.26,822.15 1399.38,778.94 1389.24,773.13">
        <lane id="52_0" index="0" speed="13.89" length="256.89" shape="1633.28,825.66 1599.28,802.76 1491.05,823.82 1398.64,780.36 1395.58,778.61"/>
    </edge>
    <edge id="53" from="15" to="43" priority="-1">
        <lane id="53_0" index="0" speed="13.89" length="63.57" shape="1366.29,716.13 1394.57,773.07"/>
        <lane id="53_1" index="1" speed="13.89" length="63.57" shape="1363.43,717.56 1391.70,774.49"/>
    </edge>
    <edge id="53a" from="43" to="52-begin" priority="-1" shape="1389.24,773.13 1399.38,778.94 1491.26,822.15 1599.62,801.06 1634.17,824.33">
        <lane id="53a_0" index="0" speed="13.89" length="257.19" shape="1397.17,775.83 1400.12,777.52 1491.47,820.48 1599.96,799.36 1635.06,823.00"/>
    </edge>
    <edge id="54" from="54-begin" to="39" priority="-1" spreadType="center" shape="1270.56,310.65 1206.30,337.50">
        <lane id="54_0" index="0" speed="13.89" length="69.64" shape="1270.56,310.65 1206.30,337.50"/>
    </edge>
    <edge id="55" from="42" to="15" priority="-1">
        <lane id="55_0" index="0" speed="13.89" length="93.69" shape="1319.94,611.31 1357.31,697.22"/>
        <lane id="55_1" index="1" speed="13.89" length="93.69" shape="1317.00,612.58 1354.37,698.50"/>
    </edge>
    <edge id="56[0]" from="15" to="29" priority="-1">
        <lane id="56[0]_0" index="0" speed="13.89" length="215.10" shape="1348.53,714.42 1152.67,803.34"/>
        <lane id="56[0]_1" index="1" speed="13.89" length="215.10" shape="1347.21,711.51 1151.35,800.43"/>
    </edge>
    <edge id="56[1][0]" from="29" to="27" priority="-1">
        <lane id="56[1][0]_0" index="0" speed="13.89" length="199.77" shape="1141.09,812.24 960.53,897.73"/>
        <lane id="56[1][0]_1" index="1" speed="13.89" length="199.77" shape="1139.72,809.35 959.16,894.84"/>
        <lane id="56[1][0]_2" index="2" speed="13.89" length="199.77" shape="1138.35,806.46 957.79,891.95"/>
    </edge>
    <edge id="56[1][1]" from="27" to="9" priority="-1">
        <lane id="56[1][1]_0" index="0" speed="13.89" length="93.10" shape="949.79,899.32 865.96,939.82"/>
        <lane id="56[1][1]_1" index="1" speed="13.89" length="93.10" shape="948.40,896.44 864.57,936.94"/>
    </edge>
    <edge id="5[1][0]+66" from="9" to="10" priority="-1">
        <lane id="5[1][0]+66_0" index="0" speed="13.89" length="42.41" shape="844.34,950.08 805.87,967.92"/>
        <lane id="5[1][0]+66_1" index="1" speed="13.89" length="42.41" shape="843.00,947.18 804.52,965.02"/>
    </edge>
    <edge id="5[1][1][1]" from="10" to="12" priority="-1">
        <lane id="5[1][1][1]_0" index="0" speed="13.89" length="90.93" shape="786.14,980.66 703.96,1019.58"/>
        <lane id="5[1][1][1]_1" index="1" speed="13.89" length="90.93" shape="784.77,977.77 702.59,1016.68"/>
        <lane id="5[1][1][1]_2" index="2" speed="13.89" length="90.93" shape="783.40,974.88 701.22,1013.79"/>
    </edge>
    <edge id="6" from="6-begin" to="13" priority="-1" spreadType="center" shape="20.41,1310.92 97.43,1276.96 232.19,1217.07">
        <lane id="6_0" index="0" speed="13.89" length="232.90" shape="19.76,1309.46 96.78,1275.50 232.69,1215.10"/>
        <lane id="6_1" index="1" speed="13.89" length="232.90" shape="21.06,1312.38 98.08,1278.42 233.99,1218.02"/>
    </edge>
    <edge id="63[0]" from="63-begin" to="16" priority="-1" spreadType="center" shape="14.51,573.97 41.66,595.80 100.11,655.62">
        <lane id="63[0]_0" index="0" speed="13.89" length="118.31" shape="16.52,571.48 43.81,593.43 102.28,653.27"/>
        <lane id="63[0]_1" index="1" speed="13.89" length="118.31" shape="14.51,573.97 41.66,595.80 99.99,655.50"/>
        <lane id="63[0]_2" index="2" speed="13.89" length="118.31" shape="12.50,576.46 39.51,598.17 97.71,657.74"/>
    </edge>
    <edge id="63[1]" from="16" to="5" priority="-1" spreadType="center" shape="100.11,655.62 166.70,733.85 186.05,756.77 198.20,769.76 228.23,810.81">
        <lane id="63[1]_0" index="0" speed="13.89" length="182.95" shape="102.65,653.67 169.14,731.78 188.44,754.64 200.67,767.71 220.03,794.18"/>
        <lane id="63[1]_1" index="1" speed="13.89" length="182.95" shape="100.22,655.75 166.70,733.85 186.05,756.77 198.20,769.76 217.45,796.07"/>
        <lane id="63[1]_2" index="2" speed="13.89" length="182.95" shape="97.78,657.82 164.26,735.92 183.66,758.90 195.73,771.81 214.86,797.96"/>
    </edge>
    <edge id="64" from="9" to="64-DestinationNode" priority="-1" spreadType="center" shape="864.52,950.00 894.40,1012.95">
        <lane id="64_0" index="0" speed="13.89" length="60.79" shape="868.33,958.03 894.40,1012.95"/>
    </edge>
    <edge id="65" from="65-begin" to="9" priority="-1" spreadType="center" shape="964.78,1199.96 951.24,1169.03 927.13,1115.29 897.91,1047.36 882.73,1013.14 853.73,953.16">
        <lane id="65_0" index="0" speed="13.89" length="260.01" shape="964.78,1199.96 951.24,1169.03 927.13,1115.29 897.91,1047.36 882.73,1013.14 858.37,962.76"/>
    </edge>
    <edge id="67" from="9" to="26" priority="-1" spreadType="center" shape="853.46,926.64 774.98,758.78 706.29,793.85">
        <lane id="67_0" index="0" speed="13.89" length="245.60" shape="853.46,926.64 774.98,758.78 721.28,786.20"/>
    </edge>
    <edge id="7" from="14" to="4" priority="-1" spreadType="center" shape="310.55,1183.22 327.82,1175.91 348.88,1167.43">
        <lane id="7_0" index="0" speed="13.89" length="36.68" shape="312.69,1178.84 326.60,1172.95 346.68,1164.87"/>
        <lane id="7_1" index="1" speed="13.89" length="36.68" shape="313.94,1181.79 327.82,1175.91 347.86,1167.84"/>
        <lane id="7_2" index="2" speed="13.89" length="36.68" shape="315.18,1184.73 329.04,1178.87 349.04,1170.81"/>
    </edge>
    <edge id="70" from="9" to="70-end" priority="-1" spreadType="center" shape="856.81,948.57 858.46,952.53 888.17,1015.99">
        <lane id="70_0" index="0" speed="13.89" length="60.87" shape="862.36,960.86 888.17,1015.99"/>
    </edge>
    <edge id="71" from="71-SourceNode" to="9" priority="-1" spreadType="center" shape="891.35,1014.51 861.26,951.68">
        <lane id="71_0" index="0" speed="13.89" length="60.89" shape="891.35,1014.51 865.05,959.59"/>
    </edge>
    <edge id="76" from="76-SourceNode" to="76-DestinationNode" priority="-1" spreadType="center" shape="723.32,1027.44 711.65,1030.91 703.98,1031.02 700.51,1028.18 697.67,1022.92">
        <lane id="76_0" index="0" speed="13.89" length="30.31" shape="723.32,1027.44 711.65,1030.91 703.98,1031.02 700.51,1028.18 697.67,1022.92"/>
    </edge>
    <edge id="8" from="12" to="4" priority="-1">
        <lane id="8_0" index="0" speed="13.89" length="340.87" shape="691.92,1028.66 381.03,1168.46"/>
        <lane id="8_1" index="1" speed="13.89" length="340.87" shape="690.60,1025.74 379.72,1165.55"/>
        <lane id="8_2" index="2" speed="13.89" length="340.87" shape="689.29,1022.82 378.41,1162.63"/>
        <lane id="8_3" index="3" speed="13.89" length="340.87" shape="687.98,1019.90 377.09,1159.71"/>
    </edge>
    <edge id="81" from="38" to="1" priority="-1" spreadType="center" shape="906.68,215.86 912.68,230.25 924.68,259.11 927.65,265.55">
        <lane id="81_0" index="0" speed="13.89" length="47.72" shape="910.14,215.85 915.63,229.02 927.61,257.83 928.55,259.85"/>
        <lane id="81_1" index="1" speed="13.89" length="47.72" shape="907.19,217.09 912.68,230.25 924.68,259.11 925.60,261.11"/>
        <lane id="81_2" index="2" speed="13.89" length="47.72" shape="904.24,218.32 909.73,231.48 921.75,260.39 922.66,262.37"/>
    </edge>
    <edge id="9" from="4" to="12" priority="-1">
        <lane id="9_0" index="0" allow="bus" speed="13.89" length="340.87" shape="375.78,1156.79 686.67,1016.98"/>
    </edge>
    <edge id="96" from="33" to="40" priority="-1" spreadType="center" shape="1089.51,608.71 1274.31,525.63">
        <lane id="96_0" index="0" speed="13.89" length="198.83" shape="1089.51,608.71 1270.86,527.18"/>
    </edge>
    <edge id="97" from="42" to="34" priority="-1" spreadType="center" shape="1310.59,609.26 1112.19,701.60">
        <lane id="97_0" index="0" speed="13.89" length="214.55" shape="1306.71,611.07 1112.19,701.60"/>
    </edge>
    <edge id="98" from="33" to="28" priority="-1" spreadType="center">
        <lane id="98_0" index="0" speed="13.89" length="197.04" shape="1063.09,624.98 883.06,705.07"/>
    </edge>
    <edge id="a1[1]" from="0" to="3" priority="-1" shape="427.87,409.90 442.87,405.82">
        <lane id="a1[1]_0" index="0" speed="13.89" length="0.20" shape="433.27,400.14 433.46,400.09"/>
        <lane id="a1[1]_1" index="1" speed="13.89" length="0.20" shape="434.18,403.21 434.37,403.16"/>
        <lane id="a1[1]_2" index="2" speed="13.89" length="0.20" shape="435.08,406.28 435.28,406.23"/>
    </edge>
    <edge id="m66a" from="9" to="a9" priority="-1" spreadType="center" shape="851.73,941.37 852.00,961.00 813.73,977.37">
        <lane id="m66a_0" index="0" allow="bus" speed="13.89" length="37.62" shape="851.94,962.76 815.39,978.40"/>
        <lane id="m66a_1" index="1" allow="bus" speed="13.89" length="37.62" shape="846.75,961.51 814.13,975.46"/>
    </edge>
    <edge id="m66b" from="a9" to="10" priority="-1" spreadType="center">
        <lane id="m66b_0" index="0" allow="bus" speed="13.89" length="6.99" shape="812.22,978.61 805.49,976.75"/>
        <lane id="m66b_1" index="1" allow="bus" speed="13.89" length="6.99" shape="813.08,975.53 806.34,973.67"/>
    </edge>

    <tlLogic id="218" type="static" programID="0" offset="0">
        <phase duration="24" state="rrrGGGgrrrrGGGGgrGGG"/>
        <phase duration="3"  state="rrryyyyrrrryyyyyryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="26" state="GGgrrrrGGGgrrrrrrGGG"/>
        <phase duration="3"  state="yyyrrrryyyyrrrrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="26" state="GGGrrrrrrrrrrrrrGrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrrrrrryrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="219" type="static" programID="0" offset="0">
        <phase duration="17" state="GrrrrrrrrrrGGGGGGGGrrrrrrrrr"/>
        <phase duration="3"  state="yrrrrrrrrrryyyyyyyyrrrrrrrrr"/>
        <phase duration="20" state="rrrGGGGGrrrrrrrrrrrrrGGGGGrr"/>
        <phase duration="3"  state="rrrGyyyGrrrrrrrrrrrrryyyGGrr"/>
        <phase duration="20" state="GGGGrrrGrrrrrrrGrrrrrrrrGGGG"/>
        <phase duration="3"  state="yyyyrrrGrrrrrrryrrrrrrrryyyy"/>
        <phase duration="20" state="rrrrrrrGGGGGrrrrrrGGGGrrrrrr"/>
        <phase duration="3"  state="rrrrrrryyyyyrrrrrryyyyrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="220" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGrr"/>
        <phase duration="3"  state="GGyyrr"/>
        <phase duration="42" state="GGrrGG"/>
        <phase duration="3"  state="GGrryy"/>
    </tlLogic>
    <tlLogic id="230" type="static" programID="0" offset="0">
        <phase duration="27" state="rrrGGGgrrrrGGGgrrr"/>
        <phase duration="3"  state="rrryyyyrrrrGyyyrrr"/>
        <phase duration="27" state="rrrrrrrGGGGGrrrrrr"/>
        <phase duration="3"  state="rrrrrrryyyyyrrrrrr"/>
        <phase duration="27" state="GGGGrrrrrrrrrrrGGG"/>
        <phase duration="3"  state="yyyGrrrrrrrrrrryyy"/>
    </tlLogic>
    <tlLogic id="231" type="static" programID="0" offset="0">
        <phase duration="9"  state="GGGGrrrrrrrrrrrGGGGrrrrrrrrrrrrrrrrrGGGGGrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrGGGGrrrrrrrrrrrrrrrrrGGGGGrrr"/>
        <phase duration="10" state="rrrrrrrrGGGrrrrGGGGrrrrrrrrrrrrrrrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrrrrrryyyrrrrGGGyrrrrrrrrrrrrrrrrrGGGGGrrr"/>
        <phase duration="10" state="rrrrrrrrrrrGGGGGGGrGGGrrrrrrrrrrrrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrGGGGGGGryyyrrrrrrrrrrrrrrGGGGGrrr"/>
        <phase duration="10" state="rrrrrrrrrrrGGGGGGGgrrrGGrrrrrrrrrrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrrrrrrrrryyyyGGGgrrryyrrrrrrrrrrrryyyyyrrr"/>
        <phase duration="10" state="rrrrGGGGrrrrrrrGGGGrrrrrGGGGGGrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrGGGGrrrrrrrGGGGrrrrryyyyyyrrrrrrrrrrrrrr"/>
        <phase duration="10" state="rrrrGGGGrrrrrrrGGGGrrrrrrrrrrrGGGGGGrrrrrrrr"/>
        <phase duration="3"  state="rrrrGGGGrrrrrrrGGGGrrrrrrrrrrryyyyyyrrrrrrrr"/>
        <phase duration="10" state="rrrrGGGGrrrrrrrGGGGrrrrrrrrrrrrrrrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrGGGGrrrrrrrrrrrrrrrrrrrrrryyy"/>
    </tlLogic>
    <tlLogic id="232" type="static" programID="0" offset="0">
        <phase duration="38" state="GGgGGGGgrrrGG"/>
        <phase duration="3"  state="yygyyyygrrryy"/>
        <phase duration="6"  state="rrGrrrrGrrrrr"/>
        <phase duration="3"  state="rrGrrrryrrrrr"/>
        <phase duration="37" state="GGGrrrrrGGGGr"/>
        <phase duration="3"  state="GGyrrrrryyyGr"/>
    </tlLogic>
    <tlLogic id="233" type="static" programID="0" offset="0">
        <phase duration="38" state="rrGGGgrrrrGG"/>
        <phase duration="3"  state="rrGGGgrrrryy"/>
        <phase duration="6"  state="rrGGGGrrrrrr"/>
        <phase duration="3"  state="rryyyyrrrrrr"/>
        <phase duration="37" state="GGrrrrGGGgrr"/>
        <phase duration="3"  state="yyrrrryyyyrr"/>
    </tlLogic>
    <tlLogic id="282" type="static" programID="0" offset="0">
        <phase duration="38" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yygrrryygrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrr"/>
        <phase duration="3"  state="rryrrrrryrrr"/>
        <phase duration="37" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>

    <junction id="0" type="traffic_light" x="403.54" y="415.47" incLanes="20+19a_0 20+19a_1 2[1][1][0]_0 2[1][1][0]_1 2[1][1][0]_2 22[1]_0 22[1]_1 1[0]_0 1[0]_1 1[0]_2" intLanes=":0_0_0 :0_0_1 :0_16_0 :0_3_0 :0_3_1 :0_3_2 :0_17_0 :0_7_0 :0_8_0 :0_8_1 :0_18_0 :0_11_0 :0_12_0 :0_12_1 :0_12_2 :0_19_0" shape="413.76,439.35 429.28,428.10 429.40,425.84 430.73,424.64 432.91,423.39 435.93,422.09 439.80,420.74 433.72,398.36 425.94,399.56 420.29,398.53 415.77,395.79 411.39,391.87 406.15,387.32 399.06,382.65 381.84,399.33 385.17,402.91 387.66,405.91 389.32,408.34 390.15,410.20 390.13,411.49 389.29,412.20 396.50,434.76 400.40,433.80 403.88,433.52 406.96,433.94 409.64,435.05 411.90,436.85">
        <request index="0"  response="1111100000111000" foes="1111110000111000" cont="0"/>
        <request index="1"  response="1111000001111000" foes="1111010001111000" cont="0"/>
        <request index="2"  response="1100001101111000" foes="1100001101111000" cont="1"/>
        <request index="3"  response="0000000000000000" foes="1000001100000111" cont="0"/>
        <request index="4"  response="0000000000000000" foes="1000001100000111" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000011100000111" cont="0"/>
        <request index="6"  response="0111000000000000" foes="0111011100000110" cont="1"/>
        <request index="7"  response="0001000000000000" foes="0001000000000000" cont="0"/>
        <request index="8"  response="0111000001111000" foes="0111000001111100" cont="0"/>
        <request index="9"  response="1111000001111000" foes="1111000001111100" cont="0"/>
        <request index="10" response="1111000001100011" foes="1111000001100011" cont="1"/>
        <request index="11" response="0000000000000000" foes="0000000000000001" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000011111000011" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011101000011" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000011101000111" cont="0"/>
        <request index="15" response="0000000000111000" foes="0000011000111111" cont="1"/>
    </junction>
    <junction id="1" type="traffic_light" x="929.79" y="278.76" incLanes="45_0 45_1 45_2 42_0 42_1 42_2 81_0 81_1 81_2 1[1]_0 1[1]_1 1[1]_2" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_3_0 :1_4_0 :1_4_1 :1_15_0 :1_7_0 :1_8_0 :1_16_0 :1_16_1 :1_11_0 :1_12_0 :1_12_1 :1_17_0" shape="926.80,297.83 938.76,293.26 938.41,291.16 938.69,290.40 939.27,289.85 940.15,289.48 941.33,289.32 940.98,269.91 937.10,268.77 935.25,267.30 933.45,265.21 931.71,262.52 930.02,259.22 914.76,265.74 915.19,267.79 914.94,268.51 914.38,269.03 913.51,269.35 912.33,269.47 912.87,291.14 916.38,291.25 919.43,291.76 921.99,292.67 924.07,293.99 925.68,295.71">
        <request index="0"  response="000000000010000" foes="000000000010000" cont="0"/>
        <request index="1"  response="111100000110000" foes="111111000110000" cont="0"/>
        <request index="2"  response="111000001110000" foes="111011001110000" cont="0"/>
        <request index="3"  response="000000000000000" foes="100000100000000" cont="0"/>
        <request index="4"  response="000000000000000" foes="100000100000111" cont="0"/>
        <request index="5"  response="000000000000000" foes="100001100000110" cont="0"/>
        <request index="6"  response="011000000000000" foes="011011100000100" cont="1"/>
        <request index="7"  response="001000000000000" foes="001000000000000" cont="0"/>
        <request index="8"  response="111000001111000" foes="111000001111000" cont="0"/>
        <request index="9"  response="111000001100110" foes="111000001100110" cont="1"/>
        <request index="10" response="111000001000110" foes="111000001000110" cont="1"/>
        <request index="11" response="000000000000000" foes="000000000000010" cont="0"/>
        <request index="12" response="000000000000000" foes="000011111000110" cont="0"/>
        <request index="13" response="000000000000000" foes="000011101000110" cont="0"/>
        <request index="14" response="000000000111000" foes="000011100111110" cont="1"/>
    </junction>
    <junction id="1-begin" type="dead_end" x="0.00" y="487.67" incLanes="" intLanes="" shape="-0.44,492.45 0.44,482.89"/>
    <junction id="10" type="traffic_light" x="788.90" y="970.50" incLanes="m66b_0 m66b_1 5[1][0]+66_0 5[1][0]+66_1 31_0 11[0]_0 11[0]_1" intLanes=":10_0_0 :10_0_1 :10_2_0 :10_3_0 :10_4_0 :10_4_1 :10_15_0 :10_16_0 :10_8_0 :10_9_0 :10_17_0 :10_11_0 :10_12_0 :10_12_1 :10_18_0" shape="805.06,978.29 806.77,972.12 805.03,971.34 804.78,970.90 804.96,970.43 805.54,969.92 806.54,969.37 801.16,957.76 797.52,959.33 794.46,960.38 791.96,960.93 790.03,960.96 788.68,960.49 787.89,959.51 781.96,961.92 782.46,964.34 782.28,965.36 781.80,966.25 781.03,967.01 779.98,967.64 786.82,982.11 790.47,980.27 793.30,978.79 795.73,977.77 798.21,977.29 801.18,977.43">
        <request index="0"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="1"  response="000000000010000" foes="000000000010000" cont="0"/>
        <request index="2"  response="011100001110000" foes="011111001110000" cont="0"/>
        <request index="3"  response="010000001110000" foes="010000011110000" cont="0"/>
        <request index="4"  response="000000000000000" foes="000000000001110" cont="0"/>
        <request index="5"  response="000000000000000" foes="100001000001100" cont="0"/>
        <request index="6"  response="011100000000000" foes="011111000001100" cont="1"/>
        <request index="7"  response="010000000001000" foes="010000000001000" cont="1"/>
        <request index="8"  response="001000000000000" foes="001000000000000" cont="0"/>
        <request index="9"  response="011000001100100" foes="111000001100100" cont="0"/>
        <request index="10" response="000100001000100" foes="000100001000100" cont="1"/>
        <request index="11" response="000000000000000" foes="000010001000100" cont="0"/>
        <request index="12" response="000000000000000" foes="000001101000100" cont="0"/>
        <request index="13" response="000000000000000" foes="000001011001100" cont="0"/>
        <request index="14" response="000001000100000" foes="000001000100000" cont="1"/>
    </junction>
    <junction id="10-end" type="dead_end" x="144.76" y="1263.77" incLanes="10_0" intLanes="" shape="145.41,1265.23 144.11,1262.31"/>
    <junction id="12" type="traffic_light" x="693.87" y="1015.50" incLanes="5[1][1][1]_0 5[1][1][1]_1 5[1][1][1]_2 17[1]_0 9_0" intLanes=":12_0_0 :12_0_1 :12_0_2 :12_9_0 :12_4_0 :12_4_1 :12_6_0 :12_7_0 :12_8_0" shape="704.64,1021.02 697.79,1006.56 695.61,1007.11 694.68,1006.93 693.86,1006.46 693.16,1005.68 692.56,1004.61 686.71,1007.20 687.51,1009.29 687.94,1011.09 688.01,1012.62 687.71,1013.87 687.04,1014.84 686.01,1015.53 692.57,1030.12 695.39,1028.59 697.25,1027.10 698.63,1025.62 700.01,1024.13 701.85,1022.60">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="000000000" cont="0"/>
        <request index="2" response="000000000" foes="000000000" cont="0"/>
        <request index="3" response="110000000" foes="111000000" cont="1"/>
        <request index="4" response="100000000" foes="100000000" cont="0"/>
        <request index="5" response="100000000" foes="100000000" cont="0"/>
        <request index="6" response="100001000" foes="100001000" cont="0"/>
        <request index="7" response="000000000" foes="000001000" cont="0"/>
        <request index="8" response="000000000" foes="001111000" cont="0"/>
    </junction>
    <junction id="12-begin" type="dead_end" x="1827.72" y="495.69" incLanes="" intLanes="" shape="1827.72,495.69 1831.63,504.46"/>
    <junction id="13" type="priority" x="232.19" y="1217.07" incLanes="6_0 6_1" intLanes=":13_0_0 :13_0_1" shape="236.13,1218.90 233.45,1213.08 232.04,1213.63 234.64,1219.48">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="14" type="traffic_light" x="309.23" y="1181.81" incLanes="100_0 100_1" intLanes=":14_0_0 :14_0_1 :14_0_2" shape="315.81,1186.21 312.07,1177.37 304.59,1180.42 307.26,1186.23 310.33,1185.80 311.51,1186.18 312.70,1186.56 314.08,1186.66">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="15" type="traffic_light" x="1355.82" y="705.84" incLanes="51_0 51_1 12_0 12_1 12_2 55_0 55_1 35[1][0]_0" intLanes=":15_0_0 :15_1_0 :15_2_0 :15_3_0 :15_3_1 :15_12_0 :15_6_0 :15_7_0 :15_7_1 :15_13_0 :15_10_0 :15_11_0" shape="1356.26,721.12 1367.72,715.42 1367.14,713.25 1367.30,712.33 1367.77,711.51 1368.53,710.81 1369.60,710.21 1364.26,698.48 1361.92,699.06 1360.94,698.89 1360.09,698.43 1359.37,697.66 1358.77,696.59 1349.97,700.41 1350.18,702.86 1349.61,704.00 1348.60,705.10 1347.14,706.14 1345.23,707.14 1349.20,715.88 1351.60,715.72 1352.78,716.36 1353.95,717.47 1355.11,719.06">
        <request index="0"  response="000000001000" foes="000000001000" cont="0"/>
        <request index="1"  response="110000111000" foes="111000111000" cont="0"/>
        <request index="2"  response="000000000000" foes="000010000000" cont="0"/>
        <request index="3"  response="000000000000" foes="000110000011" cont="0"/>
        <request index="4"  response="000000000000" foes="001110000010" cont="0"/>
        <request index="5"  response="110000000000" foes="111110000010" cont="1"/>
        <request index="6"  response="100000000000" foes="100000000000" cont="0"/>
        <request index="7"  response="100000111100" foes="100000111100" cont="0"/>
        <request index="8"  response="100000111000" foes="100000111000" cont="0"/>
        <request index="9"  response="100000110010" foes="100000110010" cont="1"/>
        <request index="10" response="000000000000" foes="000000100010" cont="0"/>
        <request index="11" response="000000000000" foes="001111100010" cont="0"/>
    </junction>
    <junction id="16" type="priority" x="100.11" y="655.62" incLanes="63[0]_0 63[0]_1 63[0]_2" intLanes=":16_0_0 :16_0_1 :16_0_2" shape="96.56,658.86 103.87,652.63 103.43,652.15">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="16-begin" type="dead_end" x="137.70" y="650.37" incLanes="" intLanes="" shape="135.04,652.15 140.36,648.59"/>
    <junction id="17" type="priority" x="205.77" y="745.94" incLanes="15_0 13[0]_0 13[0]_1" intLanes=":17_0_0 :17_1_0 :17_2_0 :17_3_0 :17_3_1" shape="205.62,753.79 211.51,751.30 211.06,749.09 211.26,748.15 211.76,747.34 212.55,746.64 213.62,746.06 211.11,740.18 208.53,740.74 205.80,740.27 202.93,738.78 199.91,736.27 196.74,732.73 193.43,728.16 188.11,731.72 191.74,736.52 194.90,739.77 197.74,742.28 200.38,744.91 202.96,748.47">
        <request index="0" response="01000" foes="01000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="18" type="traffic_light" x="513.17" y="614.48" incLanes="16[1]_0 26.-170_0 23_0 23_1 14_0" intLanes=":18_0_0 :18_1_0 :18_12_0 :18_3_0 :18_4_0 :18_13_0 :18_6_0 :18_7_0 :18_14_0 :18_9_0 :18_10_0 :18_15_0" shape="513.33,622.51 519.15,619.84 518.88,617.55 519.39,616.51 520.31,615.54 521.67,614.64 523.44,613.81 521.06,607.87 518.78,608.23 517.78,607.94 516.87,607.32 516.07,606.40 515.35,605.15 504.35,610.32 504.91,612.55 504.74,613.49 504.27,614.31 503.49,615.02 502.42,615.60 504.93,621.48 507.01,620.72 508.81,620.34 510.35,620.32 511.61,620.68 512.61,621.41">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="19" type="priority" x="611.12" y="827.99" incLanes="16[0]_0 17[0]_0 28a_0" intLanes=":19_0_0 :19_1_0 :19_9_0 :19_3_0 :19_4_0 :19_10_0 :19_6_0 :19_7_0 :19_8_0" shape="611.12,835.92 616.98,833.34 616.20,831.30 615.79,829.54 615.74,828.07 616.07,826.87 616.75,825.96 617.81,825.32 616.62,822.35 614.29,822.79 613.29,822.56 612.42,822.05 611.67,821.23 611.03,820.12 605.22,822.79 605.73,825.00 605.54,825.95 605.05,826.79 604.27,827.52 603.19,828.14 605.88,833.95 608.08,833.42 609.01,833.60 609.82,834.08 610.53,834.85">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000111000" foes="110111000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000100" cont="0"/>
        <request index="5" response="000000011" foes="110000111" cont="1"/>
        <request index="6" response="000000010" foes="000000010" cont="0"/>
        <request index="7" response="000111110" foes="000111110" cont="0"/>
        <request index="8" response="000110110" foes="000110110" cont="0"/>
    </junction>
    <junction id="2" type="priority" x="728.84" y="312.61" incLanes="34[1][1]_0 2[0]_0 2[0]_1 2[0]_2" intLanes=":2_0_0 :2_1_0 :2_2_0 :2_2_1 :2_2_2" shape="728.85,321.68 734.84,319.41 734.48,317.24 734.75,316.40 735.32,315.71 736.18,315.19 737.33,314.83 735.31,305.45 731.96,306.13 729.46,306.60 727.41,307.00 725.39,307.50 722.97,308.23 719.75,309.36 723.05,318.38 725.47,318.09 726.50,318.47 727.40,319.19 728.19,320.26">
        <request index="0" response="00100" foes="00100" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00001" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="2-end" type="dead_end" x="131.89" y="609.79" incLanes="2[1][1][1]b_0 2[1][1][1]b_1 2[1][1][1]b_2" intLanes="" shape="136.53,611.01 127.25,608.57"/>
    <junction id="20" type="priority" x="439.19" y="476.60" incLanes="18_0" intLanes=":20_0_0 :20_1_0 :20_1_1" shape="440.55,480.97 443.08,479.01 440.93,475.96 439.62,473.54 438.76,471.41 437.98,469.22 436.90,466.64 435.15,463.32 429.62,466.55 428.24,467.88 426.55,470.60 429.78,472.49 432.28,473.81 434.32,474.93 436.19,476.24 438.17,478.13">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="21" type="priority" x="358.45" y="370.21" incLanes="22[0]_0 22[0]_1" intLanes=":21_0_0 :21_0_1" shape="358.77,373.40 359.74,367.07 359.07,366.98 358.83,366.96 358.59,366.97 358.31,367.00 357.92,367.05">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="21-end" type="dead_end" x="300.74" y="391.00" incLanes="21_0 21_1" intLanes="" shape="301.33,394.15 300.15,387.85"/>
    <junction id="22" type="priority" x="444.94" y="456.22" incLanes="24_0 24_1 25_0 25_1" intLanes=":22_0_0 :22_0_1 :22_2_0 :22_2_1" shape="445.51,466.07 451.36,463.48 450.01,460.07 449.31,457.46 449.03,455.22 448.92,452.93 448.75,450.16 448.31,446.48 441.98,447.47 441.51,447.63 435.86,450.64">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="22-begin" type="dead_end" x="200.42" y="402.73" incLanes="" intLanes="" shape="201.11,405.86 199.73,399.60"/>
    <junction id="23" type="priority" x="799.65" y="499.76" incLanes="34[1][0]_0 37_0 34[1][2]_0 27_0" intLanes=":23_0_0 :23_1_0 :23_2_0 :23_3_0 :23_10_0 :23_5_0 :23_6_0 :23_7_0 :23_8_0 :23_9_0" shape="801.83,510.09 804.83,508.96 804.19,506.82 803.99,504.95 804.23,503.33 804.91,501.98 806.02,500.88 807.57,500.05 805.21,494.10 802.99,494.51 802.07,494.28 801.27,493.76 800.61,492.94 800.08,491.84 794.09,494.11 794.49,496.41 794.25,497.37 793.73,498.19 792.93,498.88 791.83,499.44 795.40,508.36 798.35,507.65 799.52,507.78 800.49,508.23 801.26,509.00">
        <request index="0" response="0000000000" foes="0000000000" cont="0"/>
        <request index="1" response="1100011000" foes="1111011000" cont="0"/>
        <request index="2" response="1000111000" foes="1000111000" cont="0"/>
        <request index="3" response="0000000000" foes="0001000110" cont="0"/>
        <request index="4" response="1100000000" foes="1111000110" cont="1"/>
        <request index="5" response="1000000000" foes="1000000100" cont="0"/>
        <request index="6" response="1000011010" foes="1000011010" cont="0"/>
        <request index="7" response="0100010010" foes="0100010010" cont="0"/>
        <request index="8" response="0000000000" foes="0010010010" cont="0"/>
        <request index="9" response="0000000000" foes="0001110110" cont="0"/>
    </junction>
    <junction id="24" type="priority" x="484.66" y="886.68" incLanes="29[0]_0 28_0" intLanes=":24_0_0 :24_1_0" shape="487.06,889.09 484.37,883.29 482.89,884.06 482.42,884.43 482.04,884.90 481.68,885.52 481.27,886.37">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="26" type="priority" x="714.29" y="786.85" incLanes="33_0 67_0 30_0" intLanes=":26_0_0 :26_1_0 :26_3_0" shape="714.19,795.10 720.12,792.69 719.71,790.62 719.90,789.72 720.34,788.93 721.04,788.23 722.00,787.62 720.55,784.77 717.82,785.82 715.65,786.03 713.74,785.82 711.80,785.55 709.56,785.62 706.72,786.42 707.91,789.39 710.12,789.42 711.18,790.14 712.21,791.33 713.22,792.98">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="101" cont="0"/>
        <request index="2" response="010" foes="011" cont="1"/>
    </junction>
    <junction id="26.-170" type="priority" x="670.99" y="551.28" incLanes="26_0 26_1" intLanes=":26.-170_0_0" shape="677.08,555.74 674.70,549.80 667.27,552.77 668.46,555.74 671.59,555.38 673.96,556.09 675.33,556.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="27" type="traffic_light" x="952.11" y="892.87" incLanes="56[1][0]_0 56[1][0]_1 56[1][0]_2 101_0 101_1" intLanes=":27_0_0 :27_0_1 :27_5_0 :27_3_0 :27_4_0" shape="961.22,899.18 955.74,887.61 953.59,887.80 952.59,887.25 951.63,886.25 950.72,884.82 949.87,882.96 946.89,884.15 947.29,886.25 947.09,887.15 946.63,887.95 945.91,888.64 944.92,889.24 950.49,900.76 952.64,899.99 954.35,899.82 955.85,899.96 957.34,900.10 959.06,899.94">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="11000" foes="11000" cont="1"/>
        <request index="3" response="00000" foes="00100" cont="0"/>
        <request index="4" response="00000" foes="00100" cont="0"/>
    </junction>
    <junction id="28" type="priority" x="877.86" y="707.39" incLanes="34[0]_0 98_0" intLanes=":28_0_0 :28_2_0" shape="878.43,713.13 881.40,711.94 881.00,709.69 881.24,708.73 881.77,707.89 882.60,707.16 883.71,706.54 882.41,703.61 880.23,704.10 879.32,703.90 878.54,703.39 877.88,702.59 877.35,701.50 874.35,702.62">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="1"/>
    </junction>
    <junction id="29" type="traffic_light" x="1144.02" y="802.00" incLanes="56[0]_0 56[0]_1 38[1][1]a_0 35[0]_0" intLanes=":29_0_0 :29_0_1 :29_8_0 :29_3_0 :29_4_0 :29_4_1 :29_6_0 :29_7_0" shape="1153.33,804.80 1149.37,796.06 1147.17,796.57 1146.26,796.37 1145.46,795.88 1144.77,795.09 1144.21,794.01 1138.29,796.43 1138.79,798.83 1138.60,799.84 1138.12,800.72 1137.36,801.48 1136.30,802.12 1141.77,813.69 1144.46,812.15 1146.22,810.66 1147.54,809.20 1148.85,807.75 1150.63,806.29">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11110000" cont="1"/>
        <request index="3" response="10000000" foes="10000000" cont="0"/>
        <request index="4" response="10000110" foes="10000110" cont="0"/>
        <request index="5" response="10000100" foes="10000100" cont="0"/>
        <request index="6" response="00000000" foes="00000100" cont="0"/>
        <request index="7" response="00000000" foes="00111100" cont="0"/>
    </junction>
    <junction id="3" type="priority" x="460.17" y="413.06" incLanes="2[1][0]_0 2[1][0]_1 2[1][0]_2 a1[1]_0 a1[1]_1 a1[1]_2" intLanes=":3_0_0 :3_0_1 :3_2_0 :3_2_1 :3_2_2 :3_5_0 :3_5_1 :3_5_2" shape="455.66,416.26 447.49,394.13 432.10,398.80 439.19,420.93 441.10,422.55 447.42,423.51 448.64,420.71 449.82,419.46 451.38,418.30 453.33,417.23">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="00000000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="00000000" cont="0"/>
        <request index="4" response="00000000" foes="00000000" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00000000" cont="0"/>
        <request index="7" response="00000000" foes="00000000" cont="0"/>
    </junction>
    <junction id="3-end" type="dead_end" x="182.61" y="773.13" incLanes="3[1]b_0 3[1]b_1" intLanes="" shape="181.93,773.69 186.87,769.62"/>
    <junction id="30" type="priority" x="1379.20" y="695.20" incLanes="35[1][1][0]_0" intLanes=":30_0_0 :30_0_1" shape="1382.85,693.58 1380.25,687.73 1377.81,689.72 1377.24,690.82 1376.67,691.92 1375.78,692.98 1374.25,693.94 1375.57,696.85">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="31" type="priority" x="1413.37" y="680.00" incLanes="20000+35[1][1][1][0]_0 20000+35[1][1][1][0]_1" intLanes=":31_0_0" shape="1417.02,678.37 1415.72,675.45 1412.62,675.92 1410.22,675.30 1408.84,675.27 1407.11,675.78 1409.71,681.63">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="32" type="traffic_light" x="987.74" y="424.85" incLanes="39[1][1][0]_0 47_0 38[0]a_0 36_0" intLanes=":32_0_0 :32_1_0 :32_13_0 :32_3_0 :32_4_0 :32_14_0 :32_6_0 :32_7_0 :32_15_0 :32_9_0 :32_9_1 :32_11_0 :32_16_0" shape="987.58,432.80 993.49,430.34 993.05,428.13 993.27,427.21 993.78,426.41 994.58,425.74 995.68,425.19 993.36,419.23 991.04,419.64 990.07,419.40 989.23,418.86 988.52,418.03 987.93,416.91 979.05,420.56 979.49,422.78 979.27,423.70 978.75,424.51 977.95,425.18 976.86,425.74 979.23,431.68 981.34,430.97 983.16,430.61 984.70,430.61 985.95,430.98 986.91,431.71">
        <request index="0"  response="0000000000000" foes="0000100010000" cont="0"/>
        <request index="1"  response="0000000000000" foes="1111100110000" cont="0"/>
        <request index="2"  response="0000011000000" foes="1100111110000" cont="1"/>
        <request index="3"  response="0000010000000" foes="1000010000000" cont="0"/>
        <request index="4"  response="0000110000111" foes="1000110000111" cont="0"/>
        <request index="5"  response="0111110000110" foes="0111110000110" cont="1"/>
        <request index="6"  response="0000000000000" foes="0100000000100" cont="0"/>
        <request index="7"  response="0000000000000" foes="1100000111100" cont="0"/>
        <request index="8"  response="0000000000111" foes="1100000110111" cont="1"/>
        <request index="9"  response="0000000000010" foes="0000000100010" cont="0"/>
        <request index="10" response="0000000000010" foes="0000000100010" cont="0"/>
        <request index="11" response="0000111000110" foes="0000111100110" cont="0"/>
        <request index="12" response="0000110011110" foes="0000110011110" cont="1"/>
    </junction>
    <junction id="33" type="priority" x="1069.70" y="622.04" incLanes="39[1][0]_0 38[1][0]_0" intLanes=":33_0_0 :33_1_0 :33_5_0 :33_3_0 :33_4_0" shape="1068.93,628.51 1074.84,626.04 1074.39,623.50 1075.14,620.92 1077.09,618.29 1080.25,615.63 1084.61,612.92 1090.17,610.17 1088.85,607.25 1083.19,609.68 1078.46,611.44 1074.67,612.53 1071.82,612.96 1069.90,612.73 1068.92,611.83 1063.01,614.28 1063.87,616.65 1064.35,618.68 1064.44,620.38 1064.16,621.76 1063.49,622.80 1062.44,623.52 1063.74,626.44 1065.94,625.95 1066.86,626.15 1067.67,626.64 1068.36,627.43">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="11000" foes="11000" cont="1"/>
        <request index="3" response="00000" foes="00100" cont="0"/>
        <request index="4" response="00000" foes="00100" cont="0"/>
    </junction>
    <junction id="34" type="priority" x="1104.54" y="705.44" incLanes="39[0]_0 97_0 38[1][1]_0" intLanes=":34_0_0 :34_1_0 :34_2_0 :34_3_0 :34_5_0" shape="1103.47,711.29 1109.40,708.87 1109.14,706.65 1109.54,705.65 1110.30,704.71 1111.40,703.85 1112.87,703.05 1111.51,700.15 1108.69,701.00 1107.56,700.94 1106.61,700.57 1105.84,699.87 1105.26,698.86 1099.35,701.32">
        <request index="0" response="00000" foes="10100" cont="0"/>
        <request index="1" response="01000" foes="01000" cont="0"/>
        <request index="2" response="01001" foes="11001" cont="0"/>
        <request index="3" response="00000" foes="00110" cont="0"/>
        <request index="4" response="00101" foes="00101" cont="1"/>
    </junction>
    <junction id="35" type="priority" x="958.41" y="353.60" incLanes="39[1][1][1]_0 39[1][1][1]_1 38[0]_0" intLanes=":35_0_0 :35_0_1 :35_0_2 :35_3_0" shape="953.99,359.68 962.87,356.03 959.98,348.75 948.03,353.33 949.90,355.89 950.97,356.52 952.05,357.15 953.08,358.10">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="35-end" type="dead_end" x="1653.26" y="573.00" incLanes="35[1][1][1][1]_0" intLanes="" shape="1651.96,570.08 1653.26,573.00"/>
    <junction id="36" type="traffic_light" x="1161.21" y="244.44" incLanes="48_0 48_1 48_2 40[0]_0 40[0]_1" intLanes=":36_0_0 :36_0_1 :36_2_0 :36_2_1 :36_4_0 :36_4_1" shape="1149.84,246.42 1158.58,242.46 1157.36,239.53 1156.59,237.10 1156.27,235.18 1156.40,233.76 1156.97,232.83 1157.99,232.41 1157.12,226.07 1152.93,226.26 1149.73,225.78 1147.06,225.08 1144.45,224.60 1141.43,224.77 1137.54,226.05 1143.23,240.93 1145.52,240.95 1146.64,241.64 1147.73,242.78 1148.79,244.37">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="110000" foes="110000" cont="0"/>
        <request index="3" response="100000" foes="100000" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000000" foes="001100" cont="0"/>
    </junction>
    <junction id="37" type="priority" x="991.02" y="281.03" incLanes="41_0 41_1" intLanes=":37_0_0 :37_0_1 :37_0_2" shape="992.25,284.15 991.80,277.77 988.87,277.78 987.84,277.68 986.81,277.56 985.56,277.50 983.87,277.53 984.36,287.12 987.34,286.32 988.31,285.66 989.27,285.00 990.50,284.46">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="38" type="priority" x="903.09" y="211.58" incLanes="43_0 43_1" intLanes=":38_0_0 :38_0_1 :38_0_2" shape="902.76,218.93 911.62,215.24 909.67,212.78 908.57,212.20 907.48,211.62 906.45,210.71 905.56,209.15 899.62,211.52">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="39" type="priority" x="1199.56" y="342.43" incLanes="50[1]a_0 54_0 46_0" intLanes=":39_0_0 :39_1_0 :39_7_0 :39_2_1 :39_4_0 :39_4_1 :39_6_0" shape="1199.41,350.21 1205.29,347.69 1204.53,345.56 1204.18,343.69 1204.24,342.10 1204.72,340.79 1205.61,339.75 1206.92,338.98 1205.68,336.02 1203.27,336.43 1202.22,336.12 1201.27,335.47 1200.43,334.47 1199.69,333.13 1190.95,337.09 1191.66,339.73 1191.54,340.80 1191.09,341.71 1190.33,342.44 1189.25,343.01 1191.57,348.97 1193.53,348.33 1195.22,348.03 1196.66,348.06 1197.84,348.44 1198.75,349.16">
        <request index="0" response="0000000" foes="0000000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="0100000" foes="0100000" cont="1"/>
        <request index="3" response="0000000" foes="0000000" cont="0"/>
        <request index="4" response="0000000" foes="0000010" cont="0"/>
        <request index="5" response="0000000" foes="0000110" cont="0"/>
        <request index="6" response="0000000" foes="0000010" cont="0"/>
    </junction>
    <junction id="4" type="traffic_light" x="359.25" y="1165.98" incLanes="3[0]_0 3[0]_1 8_0 8_1 8_2 8_3 4[1][1][0]_0 4[1][1][0]_1 7_0 7_1 7_2" intLanes=":4_0_0 :4_1_0 :4_1_1 :4_15_0 :4_4_0 :4_5_0 :4_16_0 :4_16_1 :4_8_0 :4_9_0 :4_9_1 :4_17_0 :4_12_0 :4_13_0 :4_18_0" shape="359.78,1183.80 371.59,1178.85 372.02,1176.22 373.34,1174.78 375.39,1173.24 378.17,1171.63 381.69,1169.92 375.13,1155.33 372.77,1155.45 371.66,1154.77 370.58,1153.60 369.54,1151.95 368.54,1149.80 354.92,1155.51 354.63,1158.03 353.48,1159.32 351.68,1160.65 349.21,1162.00 346.08,1163.38 351.33,1176.56 354.33,1176.54 355.76,1177.44 357.15,1178.95 358.49,1181.07">
        <request index="0"  response="000000000100000" foes="000100000100000" cont="0"/>
        <request index="1"  response="111000001100000" foes="111100001100000" cont="0"/>
        <request index="2"  response="110000011100000" foes="110100011100000" cont="0"/>
        <request index="3"  response="110011111100000" foes="110011111100000" cont="1"/>
        <request index="4"  response="000000000000000" foes="000001000000000" cont="0"/>
        <request index="5"  response="000000000000000" foes="100111000001111" cont="0"/>
        <request index="6"  response="011000000000000" foes="011111000001110" cont="1"/>
        <request index="7"  response="010000000000000" foes="010111000001100" cont="1"/>
        <request index="8"  response="010000000000000" foes="010000000001000" cont="0"/>
        <request index="9"  response="010000011110000" foes="010000011111000" cont="0"/>
        <request index="10" response="110000011100000" foes="110000011101000" cont="0"/>
        <request index="11" response="110000011100111" foes="110000011100111" cont="1"/>
        <request index="12" response="000000000000000" foes="000000001000010" cont="0"/>
        <request index="13" response="000000000000000" foes="000111111001110" cont="0"/>
        <request index="14" response="000000000100000" foes="000110000101110" cont="1"/>
    </junction>
    <junction id="40" type="priority" x="1277.15" y="523.70" incLanes="50[1]_0 49[0]_0 96_0" intLanes=":40_0_0 :40_4_0 :40_2_0 :40_3_0" shape="1276.64,530.64 1282.53,528.12 1278.17,517.96 1272.29,520.48 1272.74,522.67 1272.54,523.59 1272.05,524.41 1271.27,525.12 1270.20,525.72 1271.51,528.64 1273.68,528.15 1274.59,528.34 1275.39,528.81 1276.07,529.58">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="1"/>
        <request index="2" response="0000" foes="1010" cont="0"/>
        <request index="3" response="0101" foes="0111" cont="0"/>
    </junction>
    <junction id="40-end" type="dead_end" x="1651.88" y="243.52" incLanes="40[1]_0 40[1]_1" intLanes="" shape="1651.79,240.32 1651.97,246.72"/>
    <junction id="42" type="priority" x="1313.71" y="609.02" incLanes="50[0]_0 49[1]_0" intLanes=":42_0_0 :42_1_0 :42_2_0 :42_2_1" shape="1312.60,614.50 1321.41,610.67 1320.22,608.53 1318.98,607.16 1317.72,606.19 1316.46,605.21 1315.23,603.84 1314.05,601.69 1308.17,604.21 1308.63,606.45 1308.42,607.40 1307.92,608.25 1307.12,608.99 1306.03,609.62 1307.38,612.52 1309.57,611.99 1310.50,612.17 1311.31,612.65 1312.01,613.42">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="43" type="priority" x="1389.24" y="773.13" incLanes="52_0 53_0 53_1" intLanes=":43_0_0 :43_0_1 :43_2_0" shape="1394.79,780.00 1397.97,774.44 1397.05,773.87 1396.76,773.61 1396.52,773.31 1396.28,772.91 1396.00,772.35 1384.54,778.05 1385.79,779.63 1387.22,780.05 1388.83,779.80 1390.63,779.38 1392.62,779.28">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="43-begin" type="dead_end" x="817.58" y="0.00" incLanes="" intLanes="" shape="814.64,1.26 820.52,-1.26"/>
    <junction id="44-end" type="dead_end" x="870.69" y="150.58" incLanes="44_0 44_1" intLanes="" shape="867.72,151.77 873.66,149.39"/>
    <junction id="5" type="priority" x="233.23" y="810.81" incLanes="13[1]_0 13[1]_1 63[1]_0 63[1]_1 63[1]_2" intLanes=":5_0_0 :5_0_1 :5_2_0 :5_2_1" shape="228.02,790.28 222.12,792.78 221.32,793.24 213.57,798.90 220.46,807.77 226.51,814.88 231.93,821.21 236.94,827.78 241.77,835.57 246.63,845.60 262.91,866.76">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="52-begin" type="dead_end" x="1634.17" y="824.33" incLanes="53a_0" intLanes="" shape="1634.17,824.33 1635.96,821.68 1634.17,824.33"/>
    <junction id="54-begin" type="dead_end" x="1270.56" y="310.65" incLanes="" intLanes="" shape="1269.94,309.17 1271.18,312.13"/>
    <junction id="6-begin" type="dead_end" x="20.41" y="1310.92" incLanes="" intLanes="" shape="21.70,1313.85 19.12,1307.99"/>
    <junction id="63-begin" type="dead_end" x="14.51" y="573.97" incLanes="" intLanes="" shape="11.50,577.71 17.52,570.23"/>
    <junction id="64-DestinationNode" type="dead_end" x="894.40" y="1012.95" incLanes="64_0" intLanes="" shape="895.85,1012.26 892.95,1013.64"/>
    <junction id="65-begin" type="dead_end" x="964.78" y="1199.96" incLanes="" intLanes="" shape="966.25,1199.32 963.31,1200.60"/>
    <junction id="7" type="priority" x="312.27" y="975.43" incLanes="3[1]_0 3[1]_1 29[1]_0 4[0]_0 4[0]_1" intLanes=":7_0_0 :7_0_1 :7_2_0 :7_3_0 :7_4_0 :7_4_1" shape="302.41,991.39 319.14,988.96 318.95,986.95 319.02,985.20 319.34,983.71 319.91,982.48 320.73,981.51 321.80,980.80 319.00,975.04 316.70,975.67 315.72,975.53 314.86,975.08 314.11,974.34 313.48,973.28 298.42,980.33 299.51,982.59 300.34,984.27 300.98,985.68 301.49,987.13 301.95,988.93">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="010000" foes="010000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="70-end" type="dead_end" x="888.17" y="1015.99" incLanes="70_0" intLanes="" shape="889.62,1015.31 886.72,1016.67"/>
    <junction id="71-SourceNode" type="dead_end" x="891.35" y="1014.51" incLanes="" intLanes="" shape="892.79,1013.82 889.91,1015.20"/>
    <junction id="76-DestinationNode" type="dead_end" x="697.67" y="1022.92" incLanes="76_0" intLanes="" shape="696.26,1023.68 699.08,1022.16"/>
    <junction id="76-SourceNode" type="dead_end" x="723.32" y="1027.44" incLanes="" intLanes="" shape="722.86,1025.91 723.78,1028.97"/>
    <junction id="9" type="traffic_light" x="851.73" y="941.37" incLanes="71_0 56[1][1]_0 56[1][1]_1 11[1][1]_0 11[1][1]_1 65_0" intLanes=":9_0_0 :9_1_0 :9_2_0 :9_3_0 :9_4_0 :9_20_0 :9_6_0 :9_7_0 :9_8_0 :9_9_0 :9_9_1 :9_11_0 :9_12_0 :9_13_0 :9_14_0 :9_15_0 :9_16_0 :9_17_0 :9_18_0 :9_19_0" shape="844.15,960.88 854.54,963.39 855.47,963.03 855.92,962.93 856.32,962.94 856.66,963.10 856.93,963.45 869.78,957.34 867.80,952.92 866.41,949.20 865.60,946.17 865.37,943.84 865.73,942.20 866.66,941.26 861.09,929.74 858.80,930.09 857.74,929.67 856.74,928.83 855.80,927.60 854.91,925.96 852.01,927.32 851.81,931.23 850.24,933.29 847.68,935.43 844.15,937.64 839.63,939.92 845.02,951.54">
        <request index="0"  response="00001000000010000000" foes="00001000000010000000" cont="0"/>
        <request index="1"  response="11101000000110000000" foes="11101000000110000000" cont="0"/>
        <request index="2"  response="11111000011110000000" foes="11111000011110000000" cont="0"/>
        <request index="3"  response="01000111111110000000" foes="11000111111110000000" cont="0"/>
        <request index="4"  response="10000100111110000000" foes="10000100111110000000" cont="0"/>
        <request index="5"  response="00000100000001000000" foes="00000100000001000000" cont="1"/>
        <request index="6"  response="00000000000000000000" foes="00000100000000100000" cont="0"/>
        <request index="7"  response="00000000000000000000" foes="00001100000000011111" cont="0"/>
        <request index="8"  response="00000000000000000000" foes="11101100000000011110" cont="0"/>
        <request index="9"  response="00000000000000000000" foes="11111100000000011100" cont="0"/>
        <request index="10" response="00000000000000000000" foes="11011100000000011100" cont="0"/>
        <request index="11" response="00000011000000000000" foes="11000011000000011000" cont="0"/>
        <request index="12" response="00000000000000000000" foes="01000000100000001000" cont="0"/>
        <request index="13" response="00000000000000000000" foes="01000000100000001000" cont="0"/>
        <request index="14" response="00000000011111000000" foes="11000000011111111000" cont="0"/>
        <request index="15" response="00000000011110000000" foes="11000000011110000111" cont="0"/>
        <request index="16" response="00000000011000000000" foes="00100000011000000100" cont="0"/>
        <request index="17" response="00010000001100000000" foes="00010000001100000110" cont="0"/>
        <request index="18" response="00001111111100000000" foes="00001111111100001110" cont="0"/>
        <request index="19" response="00001100111100001000" foes="00001100111100011110" cont="0"/>
    </junction>
    <junction id="a9" type="traffic_light" x="813.73" y="977.37" incLanes="m66a_0 m66a_1" intLanes=":a9_0_0 :a9_0_1" shape="816.02,979.87 813.50,973.99 811.80,980.16 813.37,980.52 813.94,980.54 814.51,980.44 815.17,980.22">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="m0" type="traffic_light" x="375.06" y="436.58" incLanes="20+19b_0 2[1][1][1]_0 2[1][1][1]_1 2[1][1][1]_2" intLanes=":m0_0_0 :m0_1_0 :m0_1_1 :m0_1_2" shape="382.31,442.99 384.00,440.27 383.31,439.65 383.25,439.38 383.38,439.13 383.69,438.90 384.20,438.70 381.28,429.55 373.50,432.04 376.57,441.14 378.01,441.07 378.90,441.30 379.92,441.69 381.05,442.25">
        <request index="0" response="0010" foes="0010" cont="0"/>
        <request index="1" response="0000" foes="0001" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="m34" type="dead_end" x="432.01" y="1339.53" incLanes="4[1][1][1]_0 4[1][1][1]_1" intLanes="" shape="432.01,1339.53 437.91,1337.06 432.01,1339.53"/>

    <junction id=":0_16_0" type="internal" x="415.21" y="419.03" incLanes=":0_2_0 22[1]_0 22[1]_1" intLanes=":0_3_0 :0_3_1 :0_3_2 :0_6_0 :0_7_0 :0_8_0 :0_8_1 :0_12_0 :0_12_1 :0_12_2 :0_15_0"/>
    <junction id=":0_17_0" type="internal" x="417.76" y="414.35" incLanes=":0_6_0 1[0]_0 1[0]_1 1[0]_2" intLanes=":0_0_0 :0_0_1 :0_2_0 :0_8_0 :0_8_1 :0_10_0 :0_11_0 :0_12_0 :0_12_1 :0_12_2"/>
    <junction id=":0_18_0" type="internal" x="407.09" y="417.06" incLanes=":0_10_0 20+19a_0 20+19a_1" intLanes=":0_0_0 :0_0_1 :0_3_0 :0_3_1 :0_3_2 :0_6_0 :0_12_0 :0_12_1 :0_12_2 :0_15_0"/>
    <junction id=":0_19_0" type="internal" x="410.29" y="419.12" incLanes=":0_15_0 2[1][1][0]_0 2[1][1][0]_1 2[1][1][0]_2" intLanes=":0_0_0 :0_0_1 :0_2_0 :0_3_0 :0_3_1 :0_3_2 :0_8_0 :0_8_1 :0_10_0"/>
    <junction id=":1_15_0" type="internal" x="928.46" y="277.20" incLanes=":1_6_0 1[1]_0 1[1]_1" intLanes=":1_1_0 :1_1_1 :1_8_0 :1_9_0 :1_9_1 :1_11_0 :1_12_0 :1_12_1"/>
    <junction id=":1_16_0" type="internal" x="927.93" y="276.02" incLanes=":1_9_0 45_0 45_1 45_2" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_4_0 :1_4_1 :1_6_0 :1_12_0 :1_12_1 :1_14_0"/>
    <junction id=":1_16_1" type="internal" x="925.12" y="270.36" incLanes=":1_9_1 45_0 45_1 45_2" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_4_0 :1_4_1 :1_6_0 :1_12_0 :1_12_1 :1_14_0"/>
    <junction id=":1_17_0" type="internal" x="929.18" y="282.64" incLanes=":1_14_0 42_0 42_1" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_4_0 :1_4_1 :1_8_0 :1_9_0 :1_9_1"/>
    <junction id=":10_15_0" type="internal" x="797.78" y="967.39" incLanes=":10_6_0 11[0]_0 11[0]_1" intLanes=":10_2_0 :10_3_0 :10_9_0 :10_10_0 :10_11_0 :10_12_0 :10_12_1"/>
    <junction id=":10_16_0" type="internal" x="803.10" y="964.80" incLanes=":10_7_0 11[0]_0 11[0]_1 31_0 m66b_1" intLanes=":10_3_0 :10_8_0 :10_12_0 :10_12_1"/>
    <junction id=":10_17_0" type="internal" x="786.12" y="961.53" incLanes=":10_10_0 11[0]_0 5[1][0]+66_1 m66b_1" intLanes=":10_2_0 :10_6_0 :10_11_0"/>
    <junction id=":10_18_0" type="internal" x="783.46" y="972.19" incLanes=":10_14_0 31_0 5[1][0]+66_0 5[1][0]+66_1 m66b_0 m66b_1" intLanes=":10_0_0 :10_0_1 :10_4_0 :10_4_1 :10_9_0"/>
    <junction id=":12_9_0" type="internal" x="694.30" y="1014.01" incLanes=":12_3_0 9_0" intLanes=":12_6_0 :12_7_0 :12_8_0"/>
    <junction id=":15_12_0" type="internal" x="1360.75" y="704.62" incLanes=":15_5_0 35[1][0]_0" intLanes=":15_1_0 :15_7_0 :15_7_1 :15_9_0 :15_10_0 :15_11_0"/>
    <junction id=":15_13_0" type="internal" x="1355.11" y="701.72" incLanes=":15_9_0 51_0 51_1" intLanes=":15_0_0 :15_1_0 :15_3_0 :15_3_1 :15_5_0 :15_11_0"/>
    <junction id=":18_12_0" type="internal" x="514.02" y="617.05" incLanes=":18_2_0 23_0" intLanes=":18_4_0 :18_5_0 :18_6_0 :18_7_0 :18_10_0 :18_11_0"/>
    <junction id=":18_13_0" type="internal" x="516.51" y="613.35" incLanes=":18_5_0 14_0" intLanes=":18_1_0 :18_2_0 :18_7_0 :18_8_0 :18_9_0 :18_10_0"/>
    <junction id=":18_14_0" type="internal" x="511.56" y="613.36" incLanes=":18_8_0 16[1]_0" intLanes=":18_0_0 :18_1_0 :18_4_0 :18_5_0 :18_10_0 :18_11_0"/>
    <junction id=":18_15_0" type="internal" x="508.60" y="616.32" incLanes=":18_11_0 26.-170_0" intLanes=":18_1_0 :18_2_0 :18_3_0 :18_4_0 :18_7_0 :18_8_0"/>
    <junction id=":19_9_0" type="internal" x="611.54" y="831.39" incLanes=":19_2_0 17[0]_0" intLanes=":19_3_0 :19_4_0 :19_7_0 :19_8_0"/>
    <junction id=":19_10_0" type="internal" x="610.65" y="824.74" incLanes=":19_5_0 16[0]_0" intLanes=":19_0_0 :19_1_0 :19_7_0 :19_8_0"/>
    <junction id=":23_10_0" type="internal" x="803.02" y="499.45" incLanes=":23_4_0 27_0" intLanes=":23_1_0 :23_2_0 :23_6_0 :23_7_0 :23_8_0 :23_9_0"/>
    <junction id=":26_3_0" type="internal" x="716.70" y="789.89" incLanes=":26_2_0 67_0" intLanes=":26_0_0 :26_1_0"/>
    <junction id=":27_5_0" type="internal" x="955.48" y="892.30" incLanes=":27_2_0 101_0 101_1" intLanes=":27_3_0 :27_4_0"/>
    <junction id=":28_2_0" type="internal" x="879.03" y="705.53" incLanes=":28_1_0 34[0]_0" intLanes=":28_0_0"/>
    <junction id=":29_8_0" type="internal" x="1147.56" y="801.53" incLanes=":29_2_0 35[0]_0" intLanes=":29_4_0 :29_4_1 :29_6_0 :29_7_0"/>
    <junction id=":32_13_0" type="internal" x="988.10" y="428.21" incLanes=":32_2_0 38[0]a_0" intLanes=":32_4_0 :32_5_0 :32_6_0 :32_7_0 :32_11_0 :32_12_0"/>
    <junction id=":32_14_0" type="internal" x="989.64" y="424.32" incLanes=":32_5_0 36_0" intLanes=":32_1_0 :32_2_0 :32_7_0 :32_8_0 :32_9_0 :32_9_1 :32_11_0"/>
    <junction id=":32_15_0" type="internal" x="986.31" y="424.40" incLanes=":32_8_0 39[1][1][0]_0" intLanes=":32_0_0 :32_1_0 :32_4_0 :32_5_0 :32_11_0 :32_12_0"/>
    <junction id=":32_16_0" type="internal" x="982.98" y="426.59" incLanes=":32_12_0 47_0" intLanes=":32_1_0 :32_2_0 :32_3_0 :32_4_0 :32_7_0 :32_8_0"/>
    <junction id=":33_5_0" type="internal" x="1070.31" y="625.69" incLanes=":33_2_0 38[1][0]_0" intLanes=":33_3_0 :33_4_0"/>
    <junction id=":34_5_0" type="internal" x="1103.51" y="700.89" incLanes=":34_4_0 39[0]_0 97_0" intLanes=":34_0_0 :34_2_0"/>
    <junction id=":39_7_0" type="internal" x="1197.28" y="337.59" incLanes=":39_2_0 46_0" intLanes=":39_1_0 :39_4_0 :39_4_1"/>
    <junction id=":4_15_0" type="internal" x="363.99" y="1173.33" incLanes=":4_3_0 4[1][1][0]_0 4[1][1][0]_1" intLanes=":4_5_0 :4_6_0 :4_6_1 :4_8_0 :4_9_0 :4_9_1 :4_13_0 :4_14_0"/>
    <junction id=":4_16_0" type="internal" x="364.82" y="1164.12" incLanes=":4_6_0 7_0 7_1" intLanes=":4_1_0 :4_1_1 :4_3_0 :4_9_0 :4_9_1 :4_11_0 :4_12_0 :4_13_0"/>
    <junction id=":4_16_1" type="internal" x="370.92" y="1161.47" incLanes=":4_6_1 7_0 7_1" intLanes=":4_1_0 :4_1_1 :4_3_0 :4_9_0 :4_9_1 :4_11_0 :4_12_0 :4_13_0"/>
    <junction id=":4_17_0" type="internal" x="362.91" y="1162.04" incLanes=":4_11_0 3[0]_0 3[0]_1" intLanes=":4_0_0 :4_1_0 :4_1_1 :4_5_0 :4_6_0 :4_6_1 :4_13_0 :4_14_0"/>
    <junction id=":4_18_0" type="internal" x="357.60" y="1170.38" incLanes=":4_14_0 8_0 8_1" intLanes=":4_1_0 :4_1_1 :4_3_0 :4_4_0 :4_5_0 :4_9_0 :4_9_1 :4_11_0"/>
    <junction id=":40_4_0" type="internal" x="1278.38" y="528.59" incLanes=":40_1_0 49[0]_0 96_0" intLanes=":40_2_0 :40_3_0"/>
    <junction id=":9_20_0" type="internal" x="865.51" y="957.68" incLanes=":9_5_0 11[1][1]_1 56[1][1]_0" intLanes=":9_6_0 :9_14_0"/>

    <connection from="100" to="7" fromLane="0" toLane="0" via=":14_0_0" tl="230" linkIndex="0" dir="s" state="O"/>
    <connection from="100" to="7" fromLane="1" toLane="1" via=":14_0_1" tl="230" linkIndex="1" dir="s" state="O"/>
    <connection from="100" to="7" fromLane="1" toLane="2" via=":14_0_2" tl="230" linkIndex="2" dir="s" state="O"/>
    <connection from="101" to="34[0]" fromLane="0" toLane="0" via=":27_3_0" tl="232" linkIndex="3" dir="r" state="O"/>
    <connection from="101" to="35[0]" fromLane="1" toLane="0" via=":27_4_0" tl="232" linkIndex="4" dir="s" state="O"/>
    <connection from="11[0]" to="33" fromLane="0" toLane="0" via=":10_11_0" tl="231" linkIndex="11" dir="r" state="O"/>
    <connection from="11[0]" to="11[1][1]" fromLane="0" toLane="0" via=":10_12_0" tl="231" linkIndex="12" dir="s" state="O"/>
    <connection from="11[0]" to="11[1][1]" fromLane="1" toLane="1" via=":10_12_1" tl="231" linkIndex="13" dir="s" state="O"/>
    <connection from="11[0]" to="5[1][1][1]" fromLane="1" toLane="2" via=":10_14_0" tl="231" linkIndex="14" dir="t" state="o"/>
    <connection from="11[1][1]" to="67" fromLane="0" toLane="0" via=":9_12_0" tl="231" linkIndex="36" dir="r" state="O"/>
    <connection from="11[1][1]" to="101" fromLane="0" toLane="0" via=":9_13_0" tl="231" linkIndex="37" dir="s" state="O"/>
    <connection from="11[1][1]" to="64" fromLane="1" toLane="0" via=":9_14_0" tl="231" linkIndex="38" dir="L" state="o"/>
    <connection from="11[1][1]" to="70" fromLane="1" toLane="0" via=":9_15_0" tl="231" linkIndex="39" dir="l" state="o"/>
    <connection from="11[1][1]" to="m66a" fromLane="1" toLane="1" via=":9_16_0" tl="231" linkIndex="40" dir="l" state="o"/>
    <connection from="12" to="53" fromLane="0" toLane="0" via=":15_2_0" tl="233" linkIndex="2" dir="r" state="O"/>
    <connection from="12" to="56[0]" fromLane="0" toLane="0" via=":15_3_0" tl="233" linkIndex="3" dir="s" state="O"/>
    <connection from="12" to="56[0]" fromLane="1" toLane="1" via=":15_3_1" tl="233" linkIndex="4" dir="s" state="O"/>
    <connection from="12" to="50[0]" fromLane="2" toLane="0" via=":15_5_0" tl="233" linkIndex="5" dir="l" state="o"/>
    <connection from="13[0]" to="14" fromLane="0" toLane="0" via=":17_2_0" dir="r" state="M"/>
    <connection from="13[0]" to="13[1]" fromLane="0" toLane="0" via=":17_3_0" dir="s" state="M"/>
    <connection from="13[0]" to="13[1]" fromLane="1" toLane="1" via=":17_3_1" dir="s" state="M"/>
    <connection from="13[1]" to="4[0]" fromLane="0" toLane="0" via=":5_0_0" dir="l" state="m"/>
    <connection from="13[1]" to="4[0]" fromLane="1" toLane="1" via=":5_0_1" dir="l" state="m"/>
    <connection from="14" to="18" fromLane="0" toLane="0" via=":18_9_0" tl="282" linkIndex="9" dir="r" state="o"/>
    <connection from="14" to="27" fromLane="0" toLane="0" via=":18_10_0" tl="282" linkIndex="10" dir="s" state="o"/>
    <connection from="14" to="17[0]" fromLane="0" toLane="0" via=":18_11_0" tl="282" linkIndex="11" dir="l" state="o"/>
    <connection from="15" to="13[1]" fromLane="0" toLane="0" via=":17_0_0" dir="r" state="m"/>
    <connection from="15" to="14" fromLane="0" toLane="0" via=":17_1_0" dir="t" state="m"/>
    <connection from="16[0]" to="29[0]" fromLane="0" toLane="0" via=":19_0_0" dir="r" state="M"/>
    <connection from="16[0]" to="16[1]" fromLane="0" toLane="0" via=":19_1_0" dir="s" state="M"/>
    <connection from="16[0]" to="30" fromLane="0" toLane="0" via=":19_2_0" dir="l" state="m"/>
    <connection from="16[1]" to="15" fromLane="0" toLane="0" via=":18_0_0" tl="282" linkIndex="0" dir="r" state="O"/>
    <connection from="16[1]" to="18" fromLane="0" toLane="0" via=":18_1_0" tl="282" linkIndex="1" dir="s" state="O"/>
    <connection from="16[1]" to="27" fromLane="0" toLane="0" via=":18_2_0" tl="282" linkIndex="2" dir="l" state="o"/>
    <connection from="17[0]" to="30" fromLane="0" toLane="0" via=":19_3_0" dir="r" state="M"/>
    <connection from="17[0]" to="17[1]" fromLane="0" toLane="0" via=":19_4_0" dir="s" state="M"/>
    <connection from="17[0]" to="29[0]" fromLane="0" toLane="0" via=":19_5_0" dir="l" state="m"/>
    <connection from="17[1]" to="11[0]" fromLane="0" toLane="0" via=":12_4_0" tl="231" linkIndex="19" dir="r" state="o"/>
    <connection from="17[1]" to="11[0]" fromLane="0" toLane="1" via=":12_4_1" tl="231" linkIndex="20" dir="r" state="o"/>
    <connection from="17[1]" to="8" fromLane="0" toLane="3" via=":12_6_0" tl="231" linkIndex="21" dir="l" state="o"/>
    <connection from="18" to="20+19b" fromLane="0" toLane="0" via=":20_0_0" dir="R" state="M"/>
    <connection from="18" to="20+19a" fromLane="0" toLane="0" via=":20_1_0" dir="s" state="M"/>
    <connection from="18" to="20+19a" fromLane="0" toLane="1" via=":20_1_1" dir="s" state="M"/>
    <connection from="1[0]" to="21" fromLane="0" toLane="0" via=":0_11_0" tl="218" linkIndex="11" dir="r" state="O"/>
    <connection from="1[0]" to="a1[1]" fromLane="0" toLane="0" via=":0_12_0" tl="218" linkIndex="12" dir="s" state="O"/>
    <connection from="1[0]" to="a1[1]" fromLane="1" toLane="1" via=":0_12_1" tl="218" linkIndex="13" dir="s" state="O"/>
    <connection from="1[0]" to="a1[1]" fromLane="2" toLane="2" via=":0_12_2" tl="218" linkIndex="14" dir="s" state="O"/>
    <connection from="1[0]" to="25" fromLane="2" toLane="1" via=":0_15_0" tl="218" linkIndex="15" dir="l" state="o"/>
    <connection from="1[1]" to="44" fromLane="0" toLane="0" via=":1_11_0" tl="219" linkIndex="11" dir="r" state="O"/>
    <connection from="1[1]" to="40[0]" fromLane="0" toLane="0" via=":1_12_0" tl="219" linkIndex="12" dir="s" state="O"/>
    <connection from="1[1]" to="40[0]" fromLane="1" toLane="1" via=":1_12_1" tl="219" linkIndex="13" dir="s" state="O"/>
    <connection from="1[1]" to="38[0]" fromLane="2" toLane="0" via=":1_14_0" tl="219" linkIndex="14" dir="l" state="o"/>
    <connection from="20+19a" to="21" fromLane="0" toLane="0" via=":0_0_0" tl="218" linkIndex="0" dir="s" state="o"/>
    <connection from="20+19a" to="21" fromLane="1" toLane="1" via=":0_0_1" tl="218" linkIndex="1" dir="s" state="o"/>
    <connection from="20+19a" to="a1[1]" fromLane="1" toLane="2" via=":0_2_0" tl="218" linkIndex="2" dir="l" state="o"/>
    <connection from="20+19b" to="2[1][1][1]b" fromLane="0" toLane="0" via=":m0_0_0" tl="218" linkIndex="16" dir="r" state="o"/>
    <connection from="20000+35[1][1][1][0]" to="35[1][1][1][1]" fromLane="1" toLane="0" via=":31_0_0" dir="s" state="M"/>
    <connection from="22[0]" to="22[1]" fromLane="0" toLane="0" via=":21_0_0" dir="s" state="M"/>
    <connection from="22[0]" to="22[1]" fromLane="1" toLane="1" via=":21_0_1" dir="s" state="M"/>
    <connection from="22[1]" to="a1[1]" fromLane="0" toLane="0" via=":0_7_0" tl="218" linkIndex="7" dir="R" state="o"/>
    <connection from="22[1]" to="25" fromLane="1" toLane="0" via=":0_8_0" tl="218" linkIndex="8" dir="s" state="o"/>
    <connection from="22[1]" to="25" fromLane="1" toLane="1" via=":0_8_1" tl="218" linkIndex="9" dir="s" state="o"/>
    <connection from="22[1]" to="2[1][1][1]" fromLane="1" toLane="2" via=":0_10_0" tl="218" linkIndex="10" dir="l" state="o"/>
    <connection from="23" to="27" fromLane="0" toLane="0" via=":18_6_0" tl="282" linkIndex="6" dir="r" state="O"/>
    <connection from="23" to="17[0]" fromLane="0" toLane="0" via=":18_7_0" tl="282" linkIndex="7" dir="s" state="O"/>
    <connection from="23" to="15" fromLane="1" toLane="0" via=":18_8_0" tl="282" linkIndex="8" dir="l" state="o"/>
    <connection from="24" to="23" fromLane="0" toLane="0" via=":22_0_0" dir="s" state="M"/>
    <connection from="24" to="23" fromLane="1" toLane="1" via=":22_0_1" dir="s" state="M"/>
    <connection from="25" to="23" fromLane="0" toLane="0" via=":22_2_0" dir="s" state="m"/>
    <connection from="25" to="23" fromLane="1" toLane="1" via=":22_2_1" dir="s" state="m"/>
    <connection from="26" to="26.-170" fromLane="1" toLane="0" via=":26.-170_0_0" dir="s" state="M"/>
    <connection from="26.-170" to="17[0]" fromLane="0" toLane="0" via=":18_3_0" tl="282" linkIndex="3" dir="r" state="o"/>
    <connection from="26.-170" to="15" fromLane="0" toLane="0" via=":18_4_0" tl="282" linkIndex="4" dir="s" state="o"/>
    <connection from="26.-170" to="18" fromLane="0" toLane="0" via=":18_5_0" tl="282" linkIndex="5" dir="l" state="o"/>
    <connection from="27" to="34[1][1]" fromLane="0" toLane="0" via=":23_8_0" dir="r" state="M"/>
    <connection from="27" to="36" fromLane="0" toLane="0" via=":23_9_0" dir="s" state="M"/>
    <connection from="28" to="28a" fromLane="0" toLane="0" via=":24_1_0" dir="s" state="M"/>
    <connection from="28a" to="16[1]" fromLane="0" toLane="0" via=":19_6_0" dir="r" state="m"/>
    <connection from="28a" to="30" fromLane="0" toLane="0" via=":19_7_0" dir="s" state="m"/>
    <connection from="28a" to="17[1]" fromLane="0" toLane="0" via=":19_8_0" dir="l" state="m"/>
    <connection from="29[0]" to="29[1]" fromLane="0" toLane="0" via=":24_0_0" dir="s" state="M"/>
    <connection from="29[1]" to="4[1][1][0]" fromLane="0" toLane="0" via=":7_2_0" dir="r" state="m"/>
    <connection from="2[0]" to="34[1][2]" fromLane="0" toLane="0" via=":2_1_0" dir="r" state="M"/>
    <connection from="2[0]" to="2[1][0]" fromLane="0" toLane="0" via=":2_2_0" dir="s" state="M"/>
    <connection from="2[0]" to="2[1][0]" fromLane="1" toLane="1" via=":2_2_1" dir="s" state="M"/>
    <connection from="2[0]" to="2[1][0]" fromLane="2" toLane="2" via=":2_2_2" dir="s" state="M"/>
    <connection from="2[1][0]" to="24" fromLane="0" toLane="0" via=":3_0_0" dir="r" state="M"/>
    <connection from="2[1][0]" to="24" fromLane="0" toLane="1" via=":3_0_1" dir="r" state="M"/>
    <connection from="2[1][0]" to="2[1][1][0]" fromLane="0" toLane="0" via=":3_2_0" dir="s" state="M"/>
    <connection from="2[1][0]" to="2[1][1][0]" fromLane="1" toLane="1" via=":3_2_1" dir="s" state="M"/>
    <connection from="2[1][0]" to="2[1][1][0]" fromLane="2" toLane="2" via=":3_2_2" dir="s" state="M"/>
    <connection from="2[1][1][0]" to="2[1][1][1]" fromLane="0" toLane="0" via=":0_3_0" tl="218" linkIndex="3" dir="s" state="O"/>
    <connection from="2[1][1][0]" to="2[1][1][1]" fromLane="1" toLane="1" via=":0_3_1" tl="218" linkIndex="4" dir="s" state="O"/>
    <connection from="2[1][1][0]" to="2[1][1][1]" fromLane="2" toLane="2" via=":0_3_2" tl="218" linkIndex="5" dir="s" state="O"/>
    <connection from="2[1][1][0]" to="21" fromLane="2" toLane="1" via=":0_6_0" tl="218" linkIndex="6" dir="l" state="o"/>
    <connection from="2[1][1][1]" to="2[1][1][1]b" fromLane="0" toLane="0" via=":m0_1_0" tl="218" linkIndex="17" dir="s" state="O"/>
    <connection from="2[1][1][1]" to="2[1][1][1]b" fromLane="1" toLane="1" via=":m0_1_1" tl="218" linkIndex="18" dir="s" state="O"/>
    <connection from="2[1][1][1]" to="2[1][1][1]b" fromLane="2" toLane="2" via=":m0_1_2" tl="218" linkIndex="19" dir="s" state="O"/>
    <connection from="30" to="31" fromLane="0" toLane="0" via=":26_2_0" dir="l" state="m"/>
    <connection from="31" to="11[1][1]" fromLane="0" toLane="0" via=":10_8_0" tl="231" linkIndex="8" dir="r" state="o"/>
    <connection from="31" to="5[1][1][1]" fromLane="0" toLane="2" via=":10_9_0" tl="231" linkIndex="9" dir="l" state="o"/>
    <connection from="31" to="33" fromLane="0" toLane="0" via=":10_10_0" tl="231" linkIndex="10" dir="t" state="o"/>
    <connection from="33" to="31" fromLane="0" toLane="0" via=":26_0_0" dir="t" state="m"/>
    <connection from="34[0]" to="34[1][0]" fromLane="0" toLane="0" via=":28_0_0" dir="s" state="M"/>
    <connection from="34[1][0]" to="26" fromLane="0" toLane="0" via=":23_0_0" dir="r" state="M"/>
    <connection from="34[1][0]" to="34[1][1]" fromLane="0" toLane="0" via=":23_1_0" dir="s" state="m"/>
    <connection from="34[1][0]" to="36" fromLane="0" toLane="0" via=":23_2_0" dir="l" state="m"/>
    <connection from="34[1][1]" to="2[1][0]" fromLane="0" toLane="0" via=":2_0_0" dir="r" state="m"/>
    <connection from="34[1][2]" to="36" fromLane="0" toLane="0" via=":23_5_0" dir="r" state="m"/>
    <connection from="34[1][2]" to="26" fromLane="0" toLane="1" via=":23_6_0" dir="l" state="m"/>
    <connection from="34[1][2]" to="34[1][1]" fromLane="0" toLane="0" via=":23_7_0" dir="t" state="m"/>
    <connection from="35[0]" to="39[0]" fromLane="0" toLane="0" via=":29_6_0" tl="232" linkIndex="11" dir="r" state="O"/>
    <connection from="35[0]" to="35[1][0]" fromLane="0" toLane="0" via=":29_7_0" tl="232" linkIndex="12" dir="s" state="O"/>
    <connection from="35[1][0]" to="50[0]" fromLane="0" toLane="0" via=":15_10_0" tl="233" linkIndex="10" dir="r" state="O"/>
    <connection from="35[1][0]" to="35[1][1][0]" fromLane="0" toLane="0" via=":15_11_0" tl="233" linkIndex="11" dir="s" state="O"/>
    <connection from="35[1][1][0]" to="20000+35[1][1][1][0]" fromLane="0" toLane="0" via=":30_0_0" dir="s" state="M"/>
    <connection from="35[1][1][0]" to="20000+35[1][1][1][0]" fromLane="0" toLane="1" via=":30_0_1" dir="s" state="M"/>
    <connection from="36" to="39[1][1][1]" fromLane="0" toLane="0" via=":32_9_0" tl="219" linkIndex="24" dir="r" state="o"/>
    <connection from="36" to="39[1][1][1]" fromLane="0" toLane="1" via=":32_9_1" tl="219" linkIndex="25" dir="r" state="o"/>
    <connection from="36" to="46" fromLane="0" toLane="0" via=":32_11_0" tl="219" linkIndex="26" dir="s" state="o"/>
    <connection from="36" to="38[1][0]" fromLane="0" toLane="0" via=":32_12_0" tl="219" linkIndex="27" dir="l" state="o"/>
    <connection from="37" to="26" fromLane="0" toLane="1" via=":23_3_0" dir="s" state="M"/>
    <connection from="37" to="34[1][1]" fromLane="0" toLane="0" via=":23_4_0" dir="l" state="m"/>
    <connection from="38[0]" to="38[0]a" fromLane="0" toLane="0" via=":35_3_0" dir="s" state="M"/>
    <connection from="38[0]a" to="46" fromLane="0" toLane="0" via=":32_6_0" tl="219" linkIndex="21" dir="r" state="O"/>
    <connection from="38[0]a" to="38[1][0]" fromLane="0" toLane="0" via=":32_7_0" tl="219" linkIndex="22" dir="s" state="O"/>
    <connection from="38[0]a" to="37" fromLane="0" toLane="0" via=":32_8_0" tl="219" linkIndex="23" dir="l" state="o"/>
    <connection from="38[1][0]" to="96" fromLane="0" toLane="0" via=":33_3_0" dir="r" state="M"/>
    <connection from="38[1][0]" to="38[1][1]" fromLane="0" toLane="0" via=":33_4_0" dir="s" state="M"/>
    <connection from="38[1][1]" to="38[1][1]a" fromLane="0" toLane="0" via=":34_3_0" dir="s" state="M"/>
    <connection from="38[1][1]" to="39[1][0]" fromLane="0" toLane="0" via=":34_4_0" dir="t" state="m"/>
    <connection from="38[1][1]a" to="35[1][0]" fromLane="0" toLane="0" via=":29_3_0" tl="232" linkIndex="8" dir="r" state="o"/>
    <connection from="38[1][1]a" to="56[1][0]" fromLane="0" toLane="1" via=":29_4_0" tl="232" linkIndex="9" dir="l" state="o"/>
    <connection from="38[1][1]a" to="56[1][0]" fromLane="0" toLane="2" via=":29_4_1" tl="232" linkIndex="10" dir="l" state="o"/>
    <connection from="39[0]" to="39[1][0]" fromLane="0" toLane="0" via=":34_0_0" dir="s" state="M"/>
    <connection from="39[1][0]" to="98" fromLane="0" toLane="0" via=":33_0_0" dir="r" state="M"/>
    <connection from="39[1][0]" to="39[1][1][0]" fromLane="0" toLane="0" via=":33_1_0" dir="s" state="M"/>
    <connection from="39[1][0]" to="96" fromLane="0" toLane="0" via=":33_2_0" dir="l" state="m"/>
    <connection from="39[1][1][0]" to="37" fromLane="0" toLane="0" via=":32_0_0" tl="219" linkIndex="15" dir="r" state="O"/>
    <connection from="39[1][1][0]" to="39[1][1][1]" fromLane="0" toLane="0" via=":32_1_0" tl="219" linkIndex="16" dir="s" state="O"/>
    <connection from="39[1][1][0]" to="46" fromLane="0" toLane="0" via=":32_2_0" tl="219" linkIndex="17" dir="l" state="o"/>
    <connection from="39[1][1][1]" to="45" fromLane="0" toLane="0" via=":35_0_0" dir="s" state="M"/>
    <connection from="39[1][1][1]" to="45" fromLane="0" toLane="1" via=":35_0_1" dir="s" state="M"/>
    <connection from="39[1][1][1]" to="45" fromLane="1" toLane="2" via=":35_0_2" dir="s" state="M"/>
    <connection from="3[0]" to="10" fromLane="0" toLane="0" via=":4_0_0" tl="230" linkIndex="3" dir="r" state="o"/>
    <connection from="3[0]" to="3[1]" fromLane="0" toLane="0" via=":4_1_0" tl="230" linkIndex="4" dir="s" state="o"/>
    <connection from="3[0]" to="3[1]" fromLane="1" toLane="1" via=":4_1_1" tl="230" linkIndex="5" dir="s" state="o"/>
    <connection from="3[0]" to="9" fromLane="1" toLane="0" via=":4_3_0" tl="230" linkIndex="6" dir="l" state="o"/>
    <connection from="3[1]" to="3[1]b" fromLane="0" toLane="0" via=":7_0_0" dir="s" state="M"/>
    <connection from="3[1]" to="3[1]b" fromLane="1" toLane="1" via=":7_0_1" dir="s" state="M"/>
    <connection from="40[0]" to="40[1]" fromLane="0" toLane="0" via=":36_4_0" tl="220" linkIndex="4" dir="s" state="O"/>
    <connection from="40[0]" to="40[1]" fromLane="1" toLane="1" via=":36_4_1" tl="220" linkIndex="5" dir="s" state="O"/>
    <connection from="41" to="42" fromLane="0" toLane="0" via=":37_0_0" dir="s" state="M"/>
    <connection from="41" to="42" fromLane="0" toLane="1" via=":37_0_1" dir="s" state="M"/>
    <connection from="41" to="42" fromLane="1" toLane="2" via=":37_0_2" dir="s" state="M"/>
    <connection from="42" to="38[0]" fromLane="0" toLane="0" via=":1_3_0" tl="219" linkIndex="3" dir="r" state="O"/>
    <connection from="42" to="2[0]" fromLane="0" toLane="0" via=":1_4_0" tl="219" linkIndex="4" dir="s" state="O"/>
    <connection from="42" to="2[0]" fromLane="1" toLane="1" via=":1_4_1" tl="219" linkIndex="5" dir="s" state="O"/>
    <connection from="42" to="44" fromLane="2" toLane="1" via=":1_6_0" tl="219" linkIndex="6" dir="l" state="o"/>
    <connection from="43" to="81" fromLane="0" toLane="0" via=":38_0_0" dir="s" state="M"/>
    <connection from="43" to="81" fromLane="0" toLane="1" via=":38_0_1" dir="s" state="M"/>
    <connection from="43" to="81" fromLane="1" toLane="2" via=":38_0_2" dir="s" state="M"/>
    <connection from="45" to="2[0]" fromLane="0" toLane="0" via=":1_0_0" tl="219" linkIndex="0" dir="r" state="o"/>
    <connection from="45" to="44" fromLane="1" toLane="0" via=":1_1_0" tl="219" linkIndex="1" dir="s" state="o"/>
    <connection from="45" to="44" fromLane="2" toLane="1" via=":1_1_1" tl="219" linkIndex="2" dir="s" state="o"/>
    <connection from="46" to="48" fromLane="0" toLane="0" via=":39_4_0" dir="r" state="M"/>
    <connection from="46" to="48" fromLane="0" toLane="1" via=":39_4_1" dir="r" state="M"/>
    <connection from="46" to="49[0]" fromLane="0" toLane="0" via=":39_6_0" dir="l" state="M"/>
    <connection from="47" to="38[1][0]" fromLane="0" toLane="0" via=":32_3_0" tl="219" linkIndex="18" dir="r" state="o"/>
    <connection from="47" to="37" fromLane="0" toLane="0" via=":32_4_0" tl="219" linkIndex="19" dir="s" state="o"/>
    <connection from="47" to="39[1][1][1]" fromLane="0" toLane="0" via=":32_5_0" tl="219" linkIndex="20" dir="l" state="o"/>
    <connection from="48" to="41" fromLane="0" toLane="0" via=":36_0_0" tl="220" linkIndex="0" dir="r" state="O"/>
    <connection from="48" to="41" fromLane="0" toLane="1" via=":36_0_1" tl="220" linkIndex="1" dir="r" state="O"/>
    <connection from="48" to="40[1]" fromLane="1" toLane="0" via=":36_2_0" tl="220" linkIndex="2" dir="l" state="o"/>
    <connection from="48" to="40[1]" fromLane="2" toLane="1" via=":36_2_1" tl="220" linkIndex="3" dir="l" state="o"/>
    <connection from="49[0]" to="49[1]" fromLane="0" toLane="0" via=":40_2_0" dir="s" state="M"/>
    <connection from="49[1]" to="55" fromLane="0" toLane="0" via=":42_2_0" dir="s" state="M"/>
    <connection from="49[1]" to="55" fromLane="0" toLane="1" via=":42_2_1" dir="s" state="M"/>
    <connection from="4[0]" to="28" fromLane="0" toLane="0" via=":7_3_0" dir="r" state="M"/>
    <connection from="4[0]" to="4[1][1][0]" fromLane="0" toLane="0" via=":7_4_0" dir="s" state="M"/>
    <connection from="4[0]" to="4[1][1][0]" fromLane="1" toLane="1" via=":7_4_1" dir="s" state="M"/>
    <connection from="4[1][1][0]" to="9" fromLane="0" toLane="0" via=":4_8_0" tl="230" linkIndex="11" dir="r" state="o"/>
    <connection from="4[1][1][0]" to="4[1][1][1]" fromLane="0" toLane="0" via=":4_9_0" tl="230" linkIndex="12" dir="s" state="o"/>
    <connection from="4[1][1][0]" to="4[1][1][1]" fromLane="1" toLane="1" via=":4_9_1" tl="230" linkIndex="13" dir="s" state="o"/>
    <connection from="4[1][1][0]" to="10" fromLane="1" toLane="0" via=":4_11_0" tl="230" linkIndex="14" dir="l" state="o"/>
    <connection from="50[0]" to="97" fromLane="0" toLane="0" via=":42_0_0" dir="r" state="M"/>
    <connection from="50[0]" to="50[1]" fromLane="0" toLane="0" via=":42_1_0" dir="s" state="M"/>
    <connection from="50[1]" to="50[1]a" fromLane="0" toLane="0" via=":40_0_0" dir="s" state="M"/>
    <connection from="50[1]" to="49[1]" fromLane="0" toLane="0" via=":40_1_0" dir="t" state="m"/>
    <connection from="50[1]a" to="47" fromLane="0" toLane="0" via=":39_0_0" dir="r" state="M"/>
    <connection from="50[1]a" to="48" fromLane="0" toLane="0" via=":39_1_0" dir="s" state="m"/>
    <connection from="51" to="56[0]" fromLane="0" toLane="0" via=":15_0_0" tl="233" linkIndex="0" dir="r" state="o"/>
    <connection from="51" to="50[0]" fromLane="1" toLane="0" via=":15_1_0" tl="233" linkIndex="1" dir="s" state="o"/>
    <connection from="52" to="51" fromLane="0" toLane="0" via=":43_0_0" dir="s" state="M"/>
    <connection from="52" to="51" fromLane="0" toLane="1" via=":43_0_1" dir="s" state="M"/>
    <connection from="53" to="53a" fromLane="0" toLane="0" via=":43_2_0" dir="s" state="M"/>
    <connection from="54" to="48" fromLane="0" toLane="1" via=":39_2_0" dir="l" state="m"/>
    <connection from="54" to="48" fromLane="0" toLane="2" via=":39_2_1" dir="l" state="M"/>
    <connection from="55" to="35[1][1][0]" fromLane="0" toLane="0" via=":15_6_0" tl="233" linkIndex="6" dir="r" state="o"/>
    <connection from="55" to="53" fromLane="0" toLane="0" via=":15_7_0" tl="233" linkIndex="7" dir="s" state="o"/>
    <connection from="55" to="53" fromLane="1" toLane="1" via=":15_7_1" tl="233" linkIndex="8" dir="s" state="o"/>
    <connection from="55" to="56[0]" fromLane="1" toLane="1" via=":15_9_0" tl="233" linkIndex="9" dir="l" state="o"/>
    <connection from="56[0]" to="56[1][0]" fromLane="0" toLane="0" via=":29_0_0" tl="232" linkIndex="5" dir="s" state="O"/>
    <connection from="56[0]" to="56[1][0]" fromLane="1" toLane="1" via=":29_0_1" tl="232" linkIndex="6" dir="s" state="O"/>
    <connection from="56[0]" to="39[0]" fromLane="1" toLane="0" via=":29_2_0" tl="232" linkIndex="7" dir="l" state="o"/>
    <connection from="56[1][0]" to="56[1][1]" fromLane="0" toLane="0" via=":27_0_0" tl="232" linkIndex="0" dir="s" state="O"/>
    <connection from="56[1][0]" to="56[1][1]" fromLane="1" toLane="1" via=":27_0_1" tl="232" linkIndex="1" dir="s" state="O"/>
    <connection from="56[1][0]" to="34[0]" fromLane="2" toLane="0" via=":27_2_0" tl="232" linkIndex="2" dir="l" state="o"/>
    <connection from="56[1][1]" to="64" fromLane="0" toLane="0" via=":9_6_0" tl="231" linkIndex="30" dir="r" state="O"/>
    <connection from="56[1][1]" to="70" fromLane="0" toLane="0" via=":9_7_0" tl="231" linkIndex="31" dir="R" state="O"/>
    <connection from="56[1][1]" to="m66a" fromLane="0" toLane="0" via=":9_8_0" tl="231" linkIndex="32" dir="R" state="O"/>
    <connection from="56[1][1]" to="5[1][0]+66" fromLane="0" toLane="0" via=":9_9_0" tl="231" linkIndex="33" dir="s" state="O"/>
    <connection from="56[1][1]" to="5[1][0]+66" fromLane="1" toLane="1" via=":9_9_1" tl="231" linkIndex="34" dir="s" state="O"/>
    <connection from="56[1][1]" to="67" fromLane="1" toLane="0" via=":9_11_0" tl="231" linkIndex="35" dir="l" state="o"/>
    <connection from="5[1][0]+66" to="5[1][1][1]" fromLane="0" toLane="1" via=":10_4_0" tl="231" linkIndex="4" dir="s" state="O"/>
    <connection from="5[1][0]+66" to="5[1][1][1]" fromLane="1" toLane="2" via=":10_4_1" tl="231" linkIndex="5" dir="s" state="O"/>
    <connection from="5[1][0]+66" to="33" fromLane="1" toLane="0" via=":10_6_0" tl="231" linkIndex="6" dir="l" state="o"/>
    <connection from="5[1][0]+66" to="11[1][1]" fromLane="1" toLane="1" via=":10_7_0" tl="231" linkIndex="7" dir="t" state="o"/>
    <connection from="5[1][1][1]" to="8" fromLane="0" toLane="0" via=":12_0_0" tl="231" linkIndex="15" dir="s" state="O"/>
    <connection from="5[1][1][1]" to="8" fromLane="1" toLane="1" via=":12_0_1" tl="231" linkIndex="16" dir="s" state="O"/>
    <connection from="5[1][1][1]" to="8" fromLane="2" toLane="2" via=":12_0_2" tl="231" linkIndex="17" dir="s" state="O"/>
    <connection from="5[1][1][1]" to="16[0]" fromLane="2" toLane="0" via=":12_3_0" tl="231" linkIndex="18" dir="l" state="o"/>
    <connection from="6" to="100" fromLane="0" toLane="0" via=":13_0_0" dir="s" state="M"/>
    <connection from="6" to="100" fromLane="1" toLane="1" via=":13_0_1" dir="s" state="M"/>
    <connection from="63[0]" to="63[1]" fromLane="0" toLane="0" via=":16_0_0" dir="s" state="M"/>
    <connection from="63[0]" to="63[1]" fromLane="1" toLane="1" via=":16_0_1" dir="s" state="M"/>
    <connection from="63[0]" to="63[1]" fromLane="2" toLane="2" via=":16_0_2" dir="s" state="M"/>
    <connection from="63[1]" to="4[0]" fromLane="1" toLane="0" via=":5_2_0" dir="l" state="M"/>
    <connection from="63[1]" to="4[0]" fromLane="2" toLane="1" via=":5_2_1" dir="l" state="M"/>
    <connection from="65" to="5[1][0]+66" fromLane="0" toLane="0" via=":9_17_0" tl="231" linkIndex="41" dir="R" state="o"/>
    <connection from="65" to="67" fromLane="0" toLane="0" via=":9_18_0" tl="231" linkIndex="42" dir="s" state="o"/>
    <connection from="65" to="101" fromLane="0" toLane="1" via=":9_19_0" tl="231" linkIndex="43" dir="l" state="o"/>
    <connection from="67" to="31" fromLane="0" toLane="0" via=":26_1_0" dir="r" state="M"/>
    <connection from="7" to="3[1]" fromLane="0" toLane="0" via=":4_12_0" tl="230" linkIndex="15" dir="r" state="O"/>
    <connection from="7" to="9" fromLane="1" toLane="0" via=":4_13_0" tl="230" linkIndex="16" dir="s" state="O"/>
    <connection from="7" to="4[1][1][1]" fromLane="2" toLane="1" via=":4_14_0" tl="230" linkIndex="17" dir="l" state="o"/>
    <connection from="71" to="70" fromLane="0" toLane="0" via=":9_0_0" tl="231" linkIndex="24" dir="r" state="o"/>
    <connection from="71" to="m66a" fromLane="0" toLane="0" via=":9_1_0" tl="231" linkIndex="25" dir="r" state="o"/>
    <connection from="71" to="5[1][0]+66" fromLane="0" toLane="1" via=":9_2_0" tl="231" linkIndex="26" dir="R" state="o"/>
    <connection from="71" to="67" fromLane="0" toLane="0" via=":9_3_0" tl="231" linkIndex="27" dir="s" state="o"/>
    <connection from="71" to="101" fromLane="0" toLane="1" via=":9_4_0" tl="231" linkIndex="28" dir="l" state="o"/>
    <connection from="71" to="64" fromLane="0" toLane="0" via=":9_5_0" tl="231" linkIndex="29" dir="t" state="o"/>
    <connection from="8" to="4[1][1][1]" fromLane="0" toLane="0" via=":4_4_0" tl="230" linkIndex="7" dir="r" state="O"/>
    <connection from="8" to="10" fromLane="1" toLane="0" via=":4_5_0" tl="230" linkIndex="8" dir="s" state="O"/>
    <connection from="8" to="3[1]" fromLane="2" toLane="0" via=":4_6_0" tl="230" linkIndex="9" dir="l" state="o"/>
    <connection from="8" to="3[1]" fromLane="3" toLane="1" via=":4_6_1" tl="230" linkIndex="10" dir="l" state="o"/>
    <connection from="81" to="40[0]" fromLane="0" toLane="0" via=":1_7_0" tl="219" linkIndex="7" dir="r" state="o"/>
    <connection from="81" to="38[0]" fromLane="0" toLane="0" via=":1_8_0" tl="219" linkIndex="8" dir="s" state="o"/>
    <connection from="81" to="2[0]" fromLane="1" toLane="1" via=":1_9_0" tl="219" linkIndex="9" dir="l" state="o"/>
    <connection from="81" to="2[0]" fromLane="2" toLane="2" via=":1_9_1" tl="219" linkIndex="10" dir="l" state="o"/>
    <connection from="9" to="16[0]" fromLane="0" toLane="0" via=":12_7_0" tl="231" linkIndex="22" dir="r" state="O"/>
    <connection from="9" to="11[0]" fromLane="0" toLane="0" via=":12_8_0" tl="231" linkIndex="23" dir="s" state="O"/>
    <connection from="96" to="49[1]" fromLane="0" toLane="0" via=":40_3_0" dir="l" state="m"/>
    <connection from="97" to="38[1][1]a" fromLane="0" toLane="0" via=":34_1_0" dir="r" state="m"/>
    <connection from="97" to="39[1][0]" fromLane="0" toLane="0" via=":34_2_0" dir="l" state="m"/>
    <connection from="98" to="34[1][0]" fromLane="0" toLane="0" via=":28_1_0" dir="l" state="m"/>
    <connection from="a1[1]" to="1[1]" fromLane="0" toLane="0" via=":3_5_0" dir="s" state="M"/>
    <connection from="a1[1]" to="1[1]" fromLane="1" toLane="1" via=":3_5_1" dir="s" state="M"/>
    <connection from="a1[1]" to="1[1]" fromLane="2" toLane="2" via=":3_5_2" dir="s" state="M"/>
    <connection from="m66a" to="m66b" fromLane="0" toLane="0" uncontrolled="1" via=":a9_0_0" dir="s" state="M"/>
    <connection from="m66a" to="m66b" fromLane="1" toLane="1" uncontrolled="1" via=":a9_0_1" dir="s" state="M"/>
    <connection from="m66b" to="5[1][1][1]" fromLane="0" toLane="0" via=":10_0_0" tl="231" linkIndex="0" dir="s" state="O"/>
    <connection from="m66b" to="5[1][1][1]" fromLane="1" toLane="1" via=":10_0_1" tl="231" linkIndex="1" dir="s" state="o"/>
    <connection from="m66b" to="33" fromLane="1" toLane="0" via=":10_2_0" tl="231" linkIndex="2" dir="L" state="o"/>
    <connection from="m66b" to="11[1][1]" fromLane="1" toLane="1" via=":10_3_0" tl="231" linkIndex="3" dir="l" state="o"/>

    <connection from=":0_0" to="21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_0" to="21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":0_2" to="a1[1]" fromLane="0" toLane="2" via=":0_16_0" dir="l" state="m"/>
    <connection from=":0_16" to="a1[1]" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":0_3" to="2[1][1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_3" to="2[1][1][1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":0_3" to="2[1][1][1]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":0_6" to="21" fromLane="0" toLane="1" via=":0_17_0" dir="l" state="m"/>
    <connection from=":0_17" to="21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":0_7" to="a1[1]" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":0_8" to="25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_8" to="25" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":0_10" to="2[1][1][1]" fromLane="0" toLane="2" via=":0_18_0" dir="l" state="m"/>
    <connection from=":0_18" to="2[1][1][1]" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":0_11" to="21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":0_12" to="a1[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_12" to="a1[1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":0_12" to="a1[1]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":0_15" to="25" fromLane="0" toLane="1" via=":0_19_0" dir="l" state="m"/>
    <connection from=":0_19" to="25" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_0" to="2[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_1" to="44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_1" to="44" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_3" to="38[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_4" to="2[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_4" to="2[0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_6" to="44" fromLane="0" toLane="1" via=":1_15_0" dir="l" state="m"/>
    <connection from=":1_15" to="44" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_7" to="40[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_8" to="38[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_9" to="2[0]" fromLane="0" toLane="1" via=":1_16_0" dir="l" state="m"/>
    <connection from=":1_16" to="2[0]" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_9" to="2[0]" fromLane="1" toLane="2" via=":1_16_1" dir="l" state="m"/>
    <connection from=":1_16" to="2[0]" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":1_11" to="44" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_12" to="40[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_12" to="40[0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_14" to="38[0]" fromLane="0" toLane="0" via=":1_17_0" dir="l" state="m"/>
    <connection from=":1_17" to="38[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":10_0" to="5[1][1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_0" to="5[1][1][1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":10_2" to="33" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":10_3" to="11[1][1]" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":10_4" to="5[1][1][1]" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_4" to="5[1][1][1]" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":10_6" to="33" fromLane="0" toLane="0" via=":10_15_0" dir="l" state="m"/>
    <connection from=":10_15" to="33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":10_7" to="11[1][1]" fromLane="0" toLane="1" via=":10_16_0" dir="t" state="m"/>
    <connection from=":10_16" to="11[1][1]" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":10_8" to="11[1][1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_9" to="5[1][1][1]" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":10_10" to="33" fromLane="0" toLane="0" via=":10_17_0" dir="t" state="m"/>
    <connection from=":10_17" to="33" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":10_11" to="33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":10_12" to="11[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_12" to="11[1][1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":10_14" to="5[1][1][1]" fromLane="0" toLane="2" via=":10_18_0" dir="t" state="m"/>
    <connection from=":10_18" to="5[1][1][1]" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":12_0" to="8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_0" to="8" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":12_0" to="8" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":12_3" to="16[0]" fromLane="0" toLane="0" via=":12_9_0" dir="l" state="m"/>
    <connection from=":12_9" to="16[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_4" to="11[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_4" to="11[0]" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":12_6" to="8" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":12_7" to="16[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_8" to="11[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_0" to="100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_0" to="100" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":14_0" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_0" to="7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":14_0" to="7" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":15_0" to="56[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_1" to="50[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_2" to="53" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_3" to="56[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_3" to="56[0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":15_5" to="50[0]" fromLane="0" toLane="0" via=":15_12_0" dir="l" state="m"/>
    <connection from=":15_12" to="50[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15_6" to="35[1][1][0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_7" to="53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_7" to="53" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":15_9" to="56[0]" fromLane="0" toLane="1" via=":15_13_0" dir="l" state="m"/>
    <connection from=":15_13" to="56[0]" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":15_10" to="50[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_11" to="35[1][1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_0" to="63[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_0" to="63[1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":16_0" to="63[1]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":17_0" to="13[1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_1" to="14" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":17_2" to="14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_3" to="13[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_3" to="13[1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":18_0" to="15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_1" to="18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_2" to="27" fromLane="0" toLane="0" via=":18_12_0" dir="l" state="m"/>
    <connection from=":18_12" to="27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_3" to="17[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_4" to="15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_5" to="18" fromLane="0" toLane="0" via=":18_13_0" dir="l" state="m"/>
    <connection from=":18_13" to="18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_6" to="27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_7" to="17[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_8" to="15" fromLane="0" toLane="0" via=":18_14_0" dir="l" state="m"/>
    <connection from=":18_14" to="15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_9" to="18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_10" to="27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_11" to="17[0]" fromLane="0" toLane="0" via=":18_15_0" dir="l" state="m"/>
    <connection from=":18_15" to="17[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_0" to="29[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_1" to="16[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_2" to="30" fromLane="0" toLane="0" via=":19_9_0" dir="l" state="m"/>
    <connection from=":19_9" to="30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_3" to="30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_4" to="17[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_5" to="29[0]" fromLane="0" toLane="0" via=":19_10_0" dir="l" state="m"/>
    <connection from=":19_10" to="29[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_6" to="16[1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_7" to="30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_8" to="17[1]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_0" to="2[1][0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_1" to="34[1][2]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_2" to="2[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_2" to="2[1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_2" to="2[1][0]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":20_0" to="20+19b" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":20_1" to="20+19a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_1" to="20+19a" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":21_0" to="22[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_0" to="22[1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":22_0" to="23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_0" to="23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":22_2" to="23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_2" to="23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":23_0" to="26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23_1" to="34[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_2" to="36" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":23_3" to="26" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":23_4" to="34[1][1]" fromLane="0" toLane="0" via=":23_10_0" dir="l" state="m"/>
    <connection from=":23_10" to="34[1][1]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":23_5" to="36" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23_6" to="26" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":23_7" to="34[1][1]" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":23_8" to="34[1][1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23_9" to="36" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_0" to="29[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_1" to="28a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_0" to="31" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":26_1" to="31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26_2" to="31" fromLane="0" toLane="0" via=":26_3_0" dir="l" state="m"/>
    <connection from=":26_3" to="31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26.-170_0" to="26.-170" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_0" to="56[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_0" to="56[1][1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":27_2" to="34[0]" fromLane="0" toLane="0" via=":27_5_0" dir="l" state="m"/>
    <connection from=":27_5" to="34[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":27_3" to="34[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":27_4" to="35[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28_0" to="34[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28_1" to="34[1][0]" fromLane="0" toLane="0" via=":28_2_0" dir="l" state="m"/>
    <connection from=":28_2" to="34[1][0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":29_0" to="56[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_0" to="56[1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":29_2" to="39[0]" fromLane="0" toLane="0" via=":29_8_0" dir="l" state="m"/>
    <connection from=":29_8" to="39[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":29_3" to="35[1][0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":29_4" to="56[1][0]" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":29_4" to="56[1][0]" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":29_6" to="39[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":29_7" to="35[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_0" to="24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_0" to="24" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":3_2" to="2[1][1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_2" to="2[1][1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3_2" to="2[1][1][0]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":3_5" to="1[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_5" to="1[1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3_5" to="1[1]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":30_0" to="20000+35[1][1][1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_0" to="20000+35[1][1][1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":31_0" to="35[1][1][1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":32_0" to="37" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":32_1" to="39[1][1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":32_2" to="46" fromLane="0" toLane="0" via=":32_13_0" dir="l" state="m"/>
    <connection from=":32_13" to="46" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":32_3" to="38[1][0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":32_4" to="37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":32_5" to="39[1][1][1]" fromLane="0" toLane="0" via=":32_14_0" dir="l" state="m"/>
    <connection from=":32_14" to="39[1][1][1]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":32_6" to="46" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":32_7" to="38[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":32_8" to="37" fromLane="0" toLane="0" via=":32_15_0" dir="l" state="m"/>
    <connection from=":32_15" to="37" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":32_9" to="39[1][1][1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":32_9" to="39[1][1][1]" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":32_11" to="46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":32_12" to="38[1][0]" fromLane="0" toLane="0" via=":32_16_0" dir="l" state="m"/>
    <connection from=":32_16" to="38[1][0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_0" to="98" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_1" to="39[1][1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_2" to="96" fromLane="0" toLane="0" via=":33_5_0" dir="l" state="m"/>
    <connection from=":33_5" to="96" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":33_3" to="96" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":33_4" to="38[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_0" to="39[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_1" to="38[1][1]a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":34_2" to="39[1][0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":34_3" to="38[1][1]a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_4" to="39[1][0]" fromLane="0" toLane="0" via=":34_5_0" dir="t" state="m"/>
    <connection from=":34_5" to="39[1][0]" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":35_0" to="45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35_0" to="45" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":35_0" to="45" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":35_3" to="38[0]a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_0" to="41" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":36_0" to="41" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":36_2" to="40[1]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":36_2" to="40[1]" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":36_4" to="40[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_4" to="40[1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":37_0" to="42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":37_0" to="42" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":37_0" to="42" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":38_0" to="81" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38_0" to="81" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":38_0" to="81" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":39_0" to="47" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":39_1" to="48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_2" to="48" fromLane="0" toLane="1" via=":39_7_0" dir="l" state="m"/>
    <connection from=":39_7" to="48" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":39_2" to="48" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":39_4" to="48" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":39_4" to="48" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":39_6" to="49[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_0" to="10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_1" to="3[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_1" to="3[1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4_3" to="9" fromLane="0" toLane="0" via=":4_15_0" dir="l" state="m"/>
    <connection from=":4_15" to="9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_4" to="4[1][1][1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_5" to="10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_6" to="3[1]" fromLane="0" toLane="0" via=":4_16_0" dir="l" state="m"/>
    <connection from=":4_16" to="3[1]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_6" to="3[1]" fromLane="1" toLane="1" via=":4_16_1" dir="l" state="m"/>
    <connection from=":4_16" to="3[1]" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":4_8" to="9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_9" to="4[1][1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_9" to="4[1][1][1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4_11" to="10" fromLane="0" toLane="0" via=":4_17_0" dir="l" state="m"/>
    <connection from=":4_17" to="10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_12" to="3[1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_13" to="9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_14" to="4[1][1][1]" fromLane="0" toLane="1" via=":4_18_0" dir="l" state="m"/>
    <connection from=":4_18" to="4[1][1][1]" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":40_0" to="50[1]a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_1" to="49[1]" fromLane="0" toLane="0" via=":40_4_0" dir="t" state="m"/>
    <connection from=":40_4" to="49[1]" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":40_2" to="49[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_3" to="49[1]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":42_0" to="97" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":42_1" to="50[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":42_2" to="55" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":42_2" to="55" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":43_0" to="51" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43_0" to="51" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":43_2" to="53a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_0" to="4[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5_0" to="4[0]" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":5_2" to="4[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5_2" to="4[0]" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":7_0" to="3[1]b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_0" to="3[1]b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":7_2" to="4[1][1][0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_3" to="28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_4" to="4[1][1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_4" to="4[1][1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9_0" to="70" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_1" to="m66a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_2" to="5[1][0]+66" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":9_3" to="67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_4" to="101" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_5" to="64" fromLane="0" toLane="0" via=":9_20_0" dir="t" state="m"/>
    <connection from=":9_20" to="64" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":9_6" to="64" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_7" to="70" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":9_8" to="m66a" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":9_9" to="5[1][0]+66" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_9" to="5[1][0]+66" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9_11" to="67" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_12" to="67" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_13" to="101" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_14" to="64" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":9_15" to="70" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_16" to="m66a" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_17" to="5[1][0]+66" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":9_18" to="67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_19" to="101" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a9_0" to="m66b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a9_0" to="m66b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m0_0" to="2[1][1][1]b" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":m0_1" to="2[1][1][1]b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m0_1" to="2[1][1][1]b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m0_1" to="2[1][1][1]b" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
