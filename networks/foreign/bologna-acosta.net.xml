<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2025-04-28 13:54:51 by Eclipse SUMO netconvert Version v1_22_0+1717-02fa9803246
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="data/input_nodes.nod.xml"/>
        <edge-files value="data/input_edges.edg.xml"/>
        <connection-files value="data/input_connections.con.xml"/>
    </input>

    <output>
        <output-file value="data/acosta_buslanes.net.xml"/>
    </output>

    <processing>
        <roundabouts.guess value="true"/>
    </processing>

    <junctions>
        <check-lane-foes.all value="true"/>
    </junctions>

    <report>
        <verbose value="x"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" checkLaneFoesAll="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-683542.41,-4928877.56" convBoundary="0.00,0.00,1817.58,1350.19" origBoundary="-346.830000,0.000000,1817.580000,2148.550000" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":0_0" function="internal">
        <lane id=":0_0_0" index="0" speed="13.89" length="10.58" shape="1406.95,813.06 1410.03,812.58 1412.11,811.70 1414.18,811.04 1417.21,811.17"/>
        <lane id=":0_0_1" index="1" speed="13.89" length="12.01" shape="1407.02,816.26 1410.55,815.81 1412.95,815.03 1415.34,814.48 1418.81,814.74"/>
    </edge>
    <edge id=":0_2" function="internal">
        <lane id=":0_2_0" index="0" speed="13.89" length="11.96" shape="1407.02,816.26 1410.68,816.34 1413.16,816.79 1415.60,817.59 1419.12,818.71"/>
        <lane id=":0_2_1" index="1" speed="13.89" length="11.96" shape="1407.10,819.46 1410.47,819.55 1412.75,819.98 1414.99,820.74 1418.24,821.79"/>
    </edge>
    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="13.89" length="13.15" shape="1503.80,840.88 1501.02,853.66"/>
        <lane id=":1_0_1" index="1" speed="13.89" length="13.15" shape="1500.71,840.08 1497.91,852.93"/>
        <lane id=":1_0_2" index="2" speed="13.89" length="13.15" shape="1497.61,839.28 1494.79,852.21"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="8.73" length="14.82" shape="1492.81,842.85 1496.99,845.08 1499.75,847.63 1501.09,850.48 1501.02,853.66"/>
        <lane id=":1_3_1" index="1" speed="7.38" length="10.33" shape="1491.56,845.80 1494.69,847.40 1496.79,849.13 1497.87,850.97 1497.91,852.93"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" speed="13.89" length="8.53" shape="612.15,933.15 610.72,931.08 609.10,930.09 607.49,929.10 606.08,927.02"/>
        <lane id=":10_0_1" index="1" speed="13.89" length="8.53" shape="612.15,933.15 609.03,925.79"/>
        <lane id=":10_0_2" index="2" speed="13.89" length="8.53" shape="612.15,933.15 611.64,930.70 612.05,928.86 612.47,927.02 611.99,924.56"/>
    </edge>
    <edge id=":11_0" function="internal">
        <lane id=":11_0_0" index="0" speed="13.89" length="17.36" shape="300.50,164.13 302.07,167.36 303.94,170.56 306.09,174.39 308.48,179.51"/>
        <lane id=":11_0_1" index="1" speed="13.89" length="17.36" shape="300.50,164.13 301.61,167.55 302.46,171.17 303.59,175.42 305.52,180.75"/>
    </edge>
    <edge id=":114-end_0" function="internal">
        <lane id=":114-end_0_0" index="0" allow="bus" speed="3.65" length="4.67" shape="781.36,1351.67 779.95,1351.39 779.27,1350.80 779.34,1349.91 780.14,1348.71"/>
    </edge>
    <edge id=":12_0" function="internal">
        <lane id=":12_0_0" index="0" speed="10.05" length="16.00" shape="323.00,238.33 320.95,234.92 318.12,232.49 314.51,231.04 310.13,230.57"/>
    </edge>
    <edge id=":12_1" function="internal">
        <lane id=":12_1_0" index="0" speed="13.89" length="22.13" shape="323.00,238.33 320.60,231.79 319.01,226.04 317.79,221.14 316.50,217.19"/>
    </edge>
    <edge id=":12_2" function="internal">
        <lane id=":12_2_0" index="0" speed="7.40" length="4.92" shape="325.94,237.07 324.62,232.34"/>
    </edge>
    <edge id=":12_9" function="internal">
        <lane id=":12_9_0" index="0" speed="7.40" length="12.00" shape="324.62,232.34 324.57,232.16 325.36,228.89 328.31,227.27 333.41,227.30"/>
    </edge>
    <edge id=":12_3" function="internal">
        <lane id=":12_3_0" index="0" speed="5.65" length="9.26" shape="332.97,230.47 330.18,230.45 328.57,231.34 328.14,233.13 328.89,235.82"/>
    </edge>
    <edge id=":12_4" function="internal">
        <lane id=":12_4_0" index="0" speed="13.89" length="22.85" shape="332.97,230.47 328.01,230.19 321.57,230.26 315.11,230.45 310.13,230.57"/>
    </edge>
    <edge id=":12_5" function="internal">
        <lane id=":12_5_0" index="0" speed="12.74" length="22.18" shape="332.97,230.47 327.62,229.04 323.09,226.36 319.38,222.41 316.50,217.19"/>
    </edge>
    <edge id=":12_6" function="internal">
        <lane id=":12_6_0" index="0" speed="11.20" length="17.09" shape="323.04,214.43 325.59,219.78 328.17,223.72 330.77,226.22 333.41,227.30"/>
    </edge>
    <edge id=":12_7" function="internal">
        <lane id=":12_7_0" index="0" speed="13.89" length="21.98" shape="320.09,215.67 328.89,235.82"/>
    </edge>
    <edge id=":12_8" function="internal">
        <lane id=":12_8_0" index="0" speed="8.88" length="8.96" shape="320.09,215.67 321.79,222.16 321.27,224.36"/>
    </edge>
    <edge id=":12_10" function="internal">
        <lane id=":12_10_0" index="0" speed="8.88" length="14.06" shape="321.27,224.36 320.70,226.81 316.81,229.61 310.13,230.57"/>
    </edge>
    <edge id=":13_0" function="internal">
        <lane id=":13_0_0" index="0" speed="5.84" length="9.13" shape="437.69,244.82 435.03,244.84 433.35,245.74 432.67,247.51 432.97,250.16"/>
    </edge>
    <edge id=":13_1" function="internal">
        <lane id=":13_1_0" index="0" speed="13.89" length="14.27" shape="437.69,244.82 423.55,242.92"/>
    </edge>
    <edge id=":13_2" function="internal">
        <lane id=":13_2_0" index="0" speed="9.78" length="3.25" shape="437.69,244.82 434.78,243.86 434.64,243.74"/>
    </edge>
    <edge id=":13_4" function="internal">
        <lane id=":13_4_0" index="0" speed="9.78" length="11.38" shape="434.64,243.74 432.28,241.81 430.20,238.66 428.53,234.42"/>
    </edge>
    <edge id=":13_3" function="internal">
        <lane id=":13_3_0" index="0" speed="13.89" length="14.25" shape="423.98,239.75 438.11,241.64"/>
    </edge>
    <edge id=":133-begin_0" function="internal">
        <lane id=":133-begin_0_0" index="0" speed="3.65" length="4.67" shape="1759.04,528.77 1760.40,529.24 1760.99,529.92 1760.80,530.79 1759.84,531.87"/>
    </edge>
    <edge id=":135-begin_0" function="internal">
        <lane id=":135-begin_0_0" index="0" speed="3.65" length="4.67" shape="929.35,1098.12 929.09,1099.54 928.51,1100.22 927.61,1100.17 926.41,1099.38"/>
    </edge>
    <edge id=":137-begin_0" function="internal">
        <lane id=":137-begin_0_0" index="0" speed="3.65" length="4.67" shape="457.42,1074.92 456.00,1074.64 455.33,1074.05 455.40,1073.16 456.20,1071.96"/>
    </edge>
    <edge id=":15_0" function="internal">
        <lane id=":15_0_0" index="0" speed="8.27" length="14.82" shape="806.34,820.46 804.50,817.98 801.70,816.79 797.94,816.90 793.22,818.31"/>
        <lane id=":15_0_1" index="1" speed="8.86" length="17.18" shape="806.34,820.46 803.95,816.69 800.77,814.58 796.80,814.13 792.04,815.33"/>
    </edge>
    <edge id=":15_2" function="internal">
        <lane id=":15_2_0" index="0" speed="10.16" length="35.53" shape="809.28,819.18 808.31,810.54 813.19,805.41 821.97,803.62 832.67,805.00"/>
    </edge>
    <edge id=":15_3" function="internal">
        <lane id=":15_3_0" index="0" speed="13.89" length="34.59" shape="801.49,788.67 803.69,791.34 809.66,794.42 819.41,797.89 832.93,801.76"/>
    </edge>
    <edge id=":15_4" function="internal">
        <lane id=":15_4_0" index="0" speed="12.76" length="30.44" shape="801.49,788.67 801.92,798.54 800.49,806.26 797.20,811.86 792.04,815.33"/>
    </edge>
    <edge id=":15_5" function="internal">
        <lane id=":15_5_0" index="0" speed="13.89" length="44.24" shape="788.59,806.58 798.07,803.89 810.61,801.81 823.23,800.91 832.93,801.76"/>
        <lane id=":15_5_1" index="1" speed="13.89" length="44.24" shape="789.76,809.55 799.02,806.91 811.07,804.92 823.19,804.11 832.67,805.00"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" speed="13.89" length="8.59" shape="665.67,854.73 663.24,855.56 661.84,856.94 660.43,858.28 658.00,859.01"/>
        <lane id=":16_0_1" index="1" speed="13.89" length="8.59" shape="665.32,851.55 662.93,852.37 661.55,853.75 660.17,855.09 657.77,855.82"/>
        <lane id=":16_0_2" index="2" speed="13.89" length="8.59" shape="665.32,851.55 657.55,852.63"/>
    </edge>
    <edge id=":17_0" function="internal">
        <lane id=":17_0_0" index="0" speed="13.89" length="3.49" shape="818.35,847.59 816.78,844.46"/>
        <lane id=":17_0_1" index="1" speed="13.89" length="3.49" shape="821.27,846.29 819.72,843.18"/>
    </edge>
    <edge id=":18_0" function="internal">
        <lane id=":18_0_0" index="0" speed="10.28" length="14.78" shape="469.94,388.44 467.79,384.21 465.44,381.10 462.88,379.11 460.11,378.25"/>
    </edge>
    <edge id=":18_1" function="internal">
        <lane id=":18_1_0" index="0" speed="7.12" length="15.25" shape="469.94,388.44 467.98,382.82 467.61,378.91 468.83,376.71 471.64,376.21"/>
    </edge>
    <edge id=":18_2" function="internal">
        <lane id=":18_2_0" index="0" speed="13.89" length="11.27" shape="471.32,379.40 460.11,378.25"/>
    </edge>
    <edge id=":18_3" function="internal">
        <lane id=":18_3_0" index="0" speed="7.84" length="9.91" shape="464.23,370.67 465.18,372.86 466.72,374.52 468.88,375.64 471.64,376.21"/>
    </edge>
    <edge id=":18_4" function="internal">
        <lane id=":18_4_0" index="0" speed="6.32" length="10.77" shape="464.23,370.67 464.78,374.23 464.27,376.68 462.72,378.02 460.11,378.25"/>
    </edge>
    <edge id=":18_5" function="internal">
        <lane id=":18_5_0" index="0" speed="13.89" length="11.25" shape="460.45,375.07 471.64,376.21"/>
    </edge>
    <edge id=":19_0" function="internal">
        <lane id=":19_0_0" index="0" speed="13.89" length="15.03" shape="381.83,379.04 380.63,375.90 379.77,372.92 378.75,369.54 377.09,365.16"/>
        <lane id=":19_0_1" index="1" speed="13.89" length="15.03" shape="381.83,379.04 381.10,375.74 381.28,372.39 381.28,368.59 380.03,363.91"/>
    </edge>
    <edge id=":19_2" function="internal">
        <lane id=":19_2_0" index="0" speed="8.06" length="10.16" shape="381.83,379.04 380.29,373.56 381.41,369.87 381.96,369.60"/>
    </edge>
    <edge id=":19_7" function="internal">
        <lane id=":19_7_0" index="0" speed="8.06" length="10.06" shape="381.96,369.60 385.19,367.99 391.64,367.90"/>
    </edge>
    <edge id=":19_3" function="internal">
        <lane id=":19_3_0" index="0" speed="5.67" length="9.24" shape="391.31,371.08 388.54,371.16 386.95,372.10 386.55,373.90 387.35,376.56"/>
    </edge>
    <edge id=":19_4" function="internal">
        <lane id=":19_4_0" index="0" speed="10.67" length="15.97" shape="391.31,371.08 385.83,370.23 381.63,368.96 378.72,367.27 377.09,365.16"/>
    </edge>
    <edge id=":19_5" function="internal">
        <lane id=":19_5_0" index="0" speed="8.79" length="10.64" shape="382.97,362.65 384.24,364.68 386.11,366.24 388.58,367.31 391.64,367.90"/>
    </edge>
    <edge id=":19_6" function="internal">
        <lane id=":19_6_0" index="0" speed="13.89" length="14.60" shape="382.97,362.65 384.20,366.12 385.13,369.62 386.08,373.11 387.35,376.56"/>
    </edge>
    <edge id=":1b_0" function="internal">
        <lane id=":1b_0_0" index="0" speed="13.89" length="16.97" shape="1477.17,835.41 1481.95,837.09 1485.03,838.72 1488.05,840.54 1492.63,842.77"/>
        <lane id=":1b_0_1" index="1" speed="13.89" length="16.97" shape="1476.29,838.49 1480.96,840.13 1483.96,841.74 1486.90,843.53 1491.38,845.72"/>
    </edge>
    <edge id=":1b_2" function="internal">
        <lane id=":1b_2_0" index="0" speed="13.89" length="16.11" shape="1479.70,848.32 1483.96,832.68"/>
        <lane id=":1b_2_1" index="1" speed="13.89" length="16.11" shape="1482.82,849.03 1487.06,833.48"/>
        <lane id=":1b_2_2" index="2" speed="13.89" length="16.11" shape="1485.94,849.73 1490.16,834.28"/>
    </edge>
    <edge id=":1c_0" function="internal">
        <lane id=":1c_0_0" index="0" speed="6.35" length="9.04" shape="1508.99,820.34 1508.77,822.84 1509.42,824.74 1510.94,826.07 1513.33,826.81"/>
    </edge>
    <edge id=":1c_1" function="internal">
        <lane id=":1c_1_0" index="0" speed="13.89" length="12.96" shape="1508.99,820.34 1505.85,832.99"/>
        <lane id=":1c_1_1" index="1" speed="13.89" length="12.96" shape="1505.87,819.61 1502.75,832.18"/>
        <lane id=":1c_1_2" index="2" speed="13.89" length="12.96" shape="1502.76,818.88 1499.66,831.38"/>
    </edge>
    <edge id=":1c_4" function="internal">
        <lane id=":1c_4_0" index="0" speed="13.89" length="16.65" shape="1496.75,825.55 1500.75,825.60 1505.06,825.85 1509.36,826.27 1513.33,826.81"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="13.89" length="8.16" shape="1433.61,814.31 1435.99,814.50 1437.64,814.23 1439.30,813.94 1441.68,814.10"/>
        <lane id=":2_0_1" index="1" speed="13.89" length="8.16" shape="1433.01,817.45 1435.40,817.64 1437.07,817.37 1438.73,817.09 1441.13,817.25"/>
        <lane id=":2_0_2" index="2" speed="13.89" length="8.16" shape="1433.01,817.45 1435.31,818.14 1436.79,818.95 1438.27,819.75 1440.58,820.40"/>
    </edge>
    <edge id=":204c_0" function="internal">
        <lane id=":204c_0_0" index="0" speed="13.89" length="16.11" shape="1458.89,1037.40 1460.17,1041.77 1461.44,1044.63 1463.06,1047.35 1465.39,1051.30"/>
        <lane id=":204c_0_1" index="1" speed="13.89" length="16.11" shape="1458.89,1037.40 1459.74,1042.09 1460.02,1045.42 1460.66,1048.60 1462.60,1052.86"/>
        <lane id=":204c_0_2" index="2" speed="13.89" length="16.11" shape="1455.79,1038.18 1456.70,1043.11 1457.04,1046.60 1457.75,1049.94 1459.80,1054.42"/>
    </edge>
    <edge id=":204c_3" function="internal">
        <lane id=":204c_3_0" index="0" speed="12.46" length="18.22" shape="1455.79,1038.18 1456.73,1043.54 1456.71,1048.24 1455.71,1052.28 1453.73,1055.66"/>
        <lane id=":204c_3_1" index="1" speed="11.44" length="15.26" shape="1452.68,1038.97 1453.52,1043.57 1453.56,1047.55 1452.80,1050.91 1451.24,1053.65"/>
    </edge>
    <edge id=":20a_0" function="internal">
        <lane id=":20a_0_0" index="0" speed="7.11" length="7.16" shape="436.10,541.34 435.80,539.40 435.10,537.79 434.00,536.53 432.49,535.61"/>
    </edge>
    <edge id=":20a_1" function="internal">
        <lane id=":20a_1_0" index="0" speed="11.84" length="7.02" shape="436.10,541.34 436.05,539.00 436.27,537.38 436.89,535.86 438.06,533.83"/>
        <lane id=":20a_1_1" index="1" speed="10.39" length="7.02" shape="439.29,541.20 439.26,539.41 439.43,538.18 439.91,537.02 440.81,535.47"/>
    </edge>
    <edge id=":20b_0" function="internal">
        <lane id=":20b_0_0" index="0" speed="8.22" length="7.16" shape="437.97,525.58 440.14,526.27 442.03,526.56 443.62,526.48 444.91,526.00"/>
        <lane id=":20b_0_1" index="1" speed="9.62" length="9.99" shape="436.84,528.58 439.72,529.45 442.29,529.77 444.56,529.55 446.52,528.77"/>
    </edge>
    <edge id=":20b_2" function="internal">
        <lane id=":20b_2_0" index="0" speed="13.89" length="9.05" shape="438.45,533.19 439.92,530.66 441.04,528.95 442.49,527.57 444.91,526.00"/>
        <lane id=":20b_2_1" index="1" speed="13.76" length="9.05" shape="441.19,534.84 442.41,532.71 443.32,531.26 444.50,530.09 446.52,528.77"/>
    </edge>
    <edge id=":20c_0" function="internal">
        <lane id=":20c_0_0" index="0" speed="6.74" length="9.95" shape="445.72,525.54 447.64,523.94 448.50,521.97 448.31,519.64 447.06,516.94"/>
    </edge>
    <edge id=":20c_1" function="internal">
        <lane id=":20c_1_0" index="0" speed="13.89" length="8.07" shape="445.72,525.54 447.86,524.29 449.35,523.46 450.90,522.77 453.22,521.90"/>
        <lane id=":20c_1_1" index="1" speed="13.89" length="8.07" shape="447.33,528.31 449.32,527.14 450.71,526.37 452.15,525.72 454.31,524.91"/>
    </edge>
    <edge id=":21_0" function="internal">
        <lane id=":21_0_0" index="0" speed="13.89" length="8.13" shape="418.88,446.71 420.07,448.76 421.23,449.96 422.42,451.14 423.70,453.15"/>
        <lane id=":21_0_1" index="1" speed="13.89" length="8.13" shape="418.88,446.71 419.63,448.99 419.80,450.67 420.00,452.34 420.83,454.58"/>
    </edge>
    <edge id=":21m_0" function="internal">
        <lane id=":21m_0_0" index="0" speed="13.89" length="7.89" shape="436.94,500.47 435.71,498.48 434.89,497.09 434.17,495.66 433.24,493.52"/>
    </edge>
    <edge id=":21m_1" function="internal">
        <lane id=":21m_1_0" index="0" speed="7.40" length="7.19" shape="431.69,500.21 432.84,498.40 433.48,496.68 433.61,495.06 433.24,493.52"/>
    </edge>
    <edge id=":23_0" function="internal">
        <lane id=":23_0_0" index="0" speed="13.89" length="26.45" shape="530.12,735.96 526.67,729.00 522.55,723.65 517.77,719.90 512.33,717.75"/>
    </edge>
    <edge id=":23_1" function="internal">
        <lane id=":23_1_0" index="0" speed="13.89" length="32.69" shape="533.08,734.75 519.38,705.07"/>
    </edge>
    <edge id=":23_2" function="internal">
        <lane id=":23_2_0" index="0" speed="13.86" length="23.05" shape="524.09,703.08 527.39,709.69 530.95,714.70 534.75,718.08 538.81,719.86"/>
    </edge>
    <edge id=":23_3" function="internal">
        <lane id=":23_3_0" index="0" speed="13.89" length="32.79" shape="524.09,703.08 539.29,732.21"/>
        <lane id=":23_3_1" index="1" speed="13.89" length="32.79" shape="524.09,703.08 536.33,733.43"/>
    </edge>
    <edge id=":23_5" function="internal">
        <lane id=":23_5_0" index="0" speed="8.57" length="8.12" shape="524.09,703.08 525.42,709.76 524.97,711.00"/>
    </edge>
    <edge id=":23_6" function="internal">
        <lane id=":23_6_0" index="0" speed="8.57" length="16.24" shape="524.97,711.00 523.57,714.90 519.03,717.81 512.33,717.75"/>
    </edge>
    <edge id=":24_0" function="internal">
        <lane id=":24_0_0" index="0" speed="13.89" length="12.60" shape="690.38,59.29 686.34,47.35"/>
    </edge>
    <edge id=":24_1" function="internal">
        <lane id=":24_1_0" index="0" speed="6.49" length="14.85" shape="690.38,59.29 690.01,56.34 691.63,55.31 695.23,56.19 700.81,59.00"/>
    </edge>
    <edge id=":25_0" function="internal">
        <lane id=":25_0_0" index="0" speed="6.41" length="9.04" shape="639.05,92.55 641.36,91.62 642.78,90.17 643.30,88.21 642.94,85.75"/>
    </edge>
    <edge id=":25_1" function="internal">
        <lane id=":25_1_0" index="0" speed="6.82" length="9.22" shape="639.05,92.55 641.58,92.28 643.64,92.81 645.25,94.15 646.41,96.31"/>
    </edge>
    <edge id=":26_0" function="internal">
        <lane id=":26_0_0" index="0" speed="13.89" length="18.88" shape="1607.68,571.23 1604.40,573.08 1601.18,576.09 1597.08,579.24 1591.17,581.52"/>
        <lane id=":26_0_1" index="1" allow="bus" speed="13.89" length="18.88" shape="1607.68,571.23 1604.23,572.61 1600.69,574.56 1596.35,576.63 1590.51,578.39"/>
        <lane id=":26_0_2" index="2" speed="13.89" length="18.88" shape="1607.68,571.23 1589.84,575.26"/>
    </edge>
    <edge id=":26_3" function="internal">
        <lane id=":26_3_0" index="0" speed="13.89" length="18.15" shape="1589.17,572.13 1606.88,568.14"/>
    </edge>
    <edge id=":26_4" function="internal">
        <lane id=":26_4_0" index="0" speed="5.77" length="9.16" shape="1596.10,586.51 1596.33,583.82 1595.58,582.09 1593.86,581.33 1591.17,581.52"/>
        <lane id=":26_4_1" index="1" allow="bus" speed="6.68" length="12.74" shape="1596.10,586.51 1596.58,582.33 1595.80,579.59 1593.78,578.28 1590.51,578.39"/>
    </edge>
    <edge id=":26_6" function="internal">
        <lane id=":26_6_0" index="0" speed="12.26" length="22.16" shape="1596.10,586.51 1598.17,579.15 1600.66,573.64 1603.56,569.97 1606.88,568.14"/>
    </edge>
    <edge id=":26_7" function="internal">
        <lane id=":26_7_0" index="0" speed="3.77" length="5.15" shape="1596.10,586.51 1597.25,585.41 1598.21,585.17 1598.97,585.79 1599.55,587.28"/>
    </edge>
    <edge id=":27_0" function="internal">
        <lane id=":27_0_0" index="0" speed="11.36" length="19.02" shape="1580.01,583.90 1575.43,585.49 1571.76,588.13 1569.00,591.80 1567.15,596.51"/>
    </edge>
    <edge id=":27_1" function="internal">
        <lane id=":27_1_0" index="0" allow="bus" speed="13.89" length="37.24" shape="1579.38,580.76 1568.16,581.19 1557.41,579.15 1548.48,576.68 1542.74,575.82"/>
    </edge>
    <edge id=":27_2" function="internal">
        <lane id=":27_2_0" index="0" speed="9.75" length="14.79" shape="1578.75,577.63 1571.74,577.00 1564.91,573.33"/>
    </edge>
    <edge id=":27_14" function="internal">
        <lane id=":27_14_0" index="0" speed="9.75" length="14.24" shape="1564.91,573.33 1564.73,573.24 1559.71,567.56 1558.63,561.19"/>
    </edge>
    <edge id=":27_3" function="internal">
        <lane id=":27_3_0" index="0" speed="6.63" length="12.54" shape="1574.24,565.05 1573.53,569.61 1573.94,572.68 1575.46,574.26 1578.09,574.36"/>
    </edge>
    <edge id=":27_4" function="internal">
        <lane id=":27_4_0" index="0" speed="13.89" length="32.19" shape="1574.24,565.05 1567.15,596.51"/>
        <lane id=":27_4_1" index="1" speed="13.89" length="32.19" shape="1571.13,564.28 1564.06,595.69"/>
        <lane id=":27_4_2" index="2" speed="13.89" length="32.19" shape="1568.02,563.51 1560.97,594.87"/>
    </edge>
    <edge id=":27_7" function="internal">
        <lane id=":27_7_0" index="0" allow="bus" speed="13.47" length="16.37" shape="1568.02,563.51 1565.70,567.43 1560.71,570.79 1555.26,572.78"/>
    </edge>
    <edge id=":27_15" function="internal">
        <lane id=":27_15_0" index="0" allow="bus" speed="13.47" length="12.90" shape="1555.26,572.78 1553.05,573.58 1542.74,575.82"/>
    </edge>
    <edge id=":27_8" function="internal">
        <lane id=":27_8_0" index="0" speed="9.37" length="13.72" shape="1541.13,566.21 1545.61,565.18 1548.99,563.75 1551.26,561.90 1552.42,559.65"/>
    </edge>
    <edge id=":27_9" function="internal">
        <lane id=":27_9_0" index="0" speed="13.89" length="36.97" shape="1541.66,569.36 1552.91,569.26 1563.59,571.33 1572.41,573.66 1578.09,574.36"/>
    </edge>
    <edge id=":27_10" function="internal">
        <lane id=":27_10_0" index="0" speed="11.07" length="10.96" shape="1542.19,572.52 1550.11,574.46 1552.38,576.10"/>
    </edge>
    <edge id=":27_16" function="internal">
        <lane id=":27_16_0" index="0" speed="11.07" length="26.24" shape="1552.38,576.10 1558.82,580.76 1565.45,588.94 1567.15,596.51"/>
    </edge>
    <edge id=":27_11" function="internal">
        <lane id=":27_11_0" index="0" speed="13.89" length="31.86" shape="1545.01,590.62 1552.42,559.65"/>
        <lane id=":27_11_1" index="1" speed="13.89" length="31.86" shape="1548.11,591.44 1555.53,560.42"/>
    </edge>
    <edge id=":27_13" function="internal">
        <lane id=":27_13_0" index="0" speed="13.89" length="16.31" shape="1551.20,592.26 1554.16,586.21 1559.62,581.21 1561.56,580.25"/>
    </edge>
    <edge id=":27_17" function="internal">
        <lane id=":27_17_0" index="0" speed="13.89" length="17.62" shape="1561.56,580.25 1567.60,577.26 1578.09,574.36"/>
    </edge>
    <edge id=":28_0" function="internal">
        <lane id=":28_0_0" index="0" speed="13.89" length="11.26" shape="703.68,239.02 692.93,242.38"/>
    </edge>
    <edge id=":28_1" function="internal">
        <lane id=":28_1_0" index="0" speed="6.55" length="9.02" shape="695.54,232.45 696.71,234.65 698.28,235.98 700.26,236.42 702.66,235.99"/>
    </edge>
    <edge id=":28_2" function="internal">
        <lane id=":28_2_0" index="0" speed="7.16" length="11.72" shape="695.54,232.45 696.51,236.18 696.39,239.08 695.20,241.15 692.93,242.38"/>
    </edge>
    <edge id=":28_3" function="internal">
        <lane id=":28_3_0" index="0" speed="13.89" length="11.11" shape="692.05,239.30 702.66,235.99"/>
    </edge>
    <edge id=":29_0" function="internal">
        <lane id=":29_0_0" index="0" speed="13.89" length="8.29" shape="1528.44,654.97 1530.46,646.89"/>
        <lane id=":29_0_1" index="1" speed="13.89" length="8.29" shape="1531.54,655.73 1533.56,647.69"/>
        <lane id=":29_0_2" index="2" speed="13.89" length="8.29" shape="1534.65,656.50 1536.66,648.49"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" speed="6.69" length="9.22" shape="1480.77,820.98 1483.41,821.11 1485.46,820.46 1486.93,819.03 1487.82,816.82"/>
        <lane id=":3_0_1" index="1" speed="8.15" length="14.20" shape="1480.21,824.13 1484.20,824.30 1487.32,823.26 1489.57,821.01 1490.94,817.54"/>
        <lane id=":3_0_2" index="2" speed="9.39" length="19.17" shape="1479.66,827.28 1485.00,827.50 1489.18,826.07 1492.20,822.98 1494.06,818.25"/>
    </edge>
    <edge id=":3_3" function="internal">
        <lane id=":3_3_0" index="0" speed="13.89" length="17.11" shape="1479.66,827.28 1485.12,827.65 1489.36,827.00 1492.98,826.07 1496.55,825.55"/>
    </edge>
    <edge id=":3_4" function="internal">
        <lane id=":3_4_0" index="0" speed="13.89" length="16.21" shape="1484.01,832.49 1487.82,816.82"/>
        <lane id=":3_4_1" index="1" speed="13.89" length="16.21" shape="1487.11,833.29 1490.94,817.54"/>
        <lane id=":3_4_2" index="2" speed="13.89" length="16.21" shape="1490.21,834.09 1494.06,818.25"/>
    </edge>
    <edge id=":30_0" function="internal">
        <lane id=":30_0_0" index="0" speed="13.89" length="11.44" shape="576.30,261.17 573.10,261.30 570.57,261.54 568.05,261.67 564.88,261.44"/>
    </edge>
    <edge id=":30_1" function="internal">
        <lane id=":30_1_0" index="0" speed="6.51" length="8.76" shape="570.74,252.58 571.16,254.93 572.23,256.62 573.95,257.63 576.31,257.97"/>
    </edge>
    <edge id=":30_2" function="internal">
        <lane id=":30_2_0" index="0" speed="7.11" length="8.90" shape="570.74,252.58 570.51,256.76 569.45,259.63 568.18,260.69"/>
    </edge>
    <edge id=":30_6" function="internal">
        <lane id=":30_6_0" index="0" speed="7.11" length="3.49" shape="568.18,260.69 567.58,261.19 564.88,261.44"/>
    </edge>
    <edge id=":30_3" function="internal">
        <lane id=":30_3_0" index="0" speed="13.89" length="11.04" shape="565.30,258.27 568.41,258.49 570.79,258.36 573.18,258.10 576.31,257.97"/>
    </edge>
    <edge id=":30_4" function="internal">
        <lane id=":30_4_0" index="0" speed="6.67" length="8.98" shape="570.14,267.47 569.92,265.10 568.97,263.31 567.29,262.09 564.88,261.44"/>
    </edge>
    <edge id=":30_5" function="internal">
        <lane id=":30_5_0" index="0" speed="7.70" length="9.38" shape="570.14,267.47 570.71,263.31 571.93,260.34 573.36,258.98"/>
    </edge>
    <edge id=":30_7" function="internal">
        <lane id=":30_7_0" index="0" speed="7.70" length="3.19" shape="573.36,258.98 573.80,258.56 576.31,257.97"/>
    </edge>
    <edge id=":31_0" function="internal">
        <lane id=":31_0_0" index="0" speed="7.62" length="12.70" shape="753.33,222.37 751.17,223.69 750.05,225.98 749.95,229.25 750.88,233.50"/>
    </edge>
    <edge id=":31_1" function="internal">
        <lane id=":31_1_0" index="0" speed="13.89" length="11.40" shape="753.33,222.37 742.49,225.89"/>
    </edge>
    <edge id=":31_2" function="internal">
        <lane id=":31_2_0" index="0" speed="6.49" length="9.03" shape="741.46,222.86 743.68,221.74 744.99,220.18 745.41,218.19 744.93,215.76"/>
    </edge>
    <edge id=":31_3" function="internal">
        <lane id=":31_3_0" index="0" speed="13.89" length="11.47" shape="741.46,222.86 752.37,219.31"/>
    </edge>
    <edge id=":31_4" function="internal">
        <lane id=":31_4_0" index="0" speed="8.29" length="2.44" shape="741.46,222.86 743.90,222.82"/>
    </edge>
    <edge id=":31_5" function="internal">
        <lane id=":31_5_0" index="0" speed="8.29" length="13.22" shape="743.90,222.82 744.15,222.81 746.61,224.57 748.86,228.13 750.88,233.50"/>
    </edge>
    <edge id=":32_0" function="internal">
        <lane id=":32_0_0" index="0" speed="6.55" length="9.05" shape="795.95,214.91 794.85,212.68 793.30,211.33 791.31,210.86 788.87,211.25"/>
    </edge>
    <edge id=":32_1" function="internal">
        <lane id=":32_1_0" index="0" speed="7.41" length="12.04" shape="795.95,214.91 795.10,211.13 795.31,208.17 796.58,206.01 798.91,204.66"/>
    </edge>
    <edge id=":32_2" function="internal">
        <lane id=":32_2_0" index="0" speed="13.89" length="11.60" shape="799.92,207.70 788.87,211.25"/>
    </edge>
    <edge id=":32_3" function="internal">
        <lane id=":32_3_0" index="0" speed="8.10" length="14.90" shape="790.00,194.50 791.89,199.61 794.00,203.01 796.35,204.69 798.91,204.66"/>
    </edge>
    <edge id=":32_4" function="internal">
        <lane id=":32_4_0" index="0" speed="9.02" length="18.13" shape="790.00,194.50 791.60,201.17 791.95,206.19 791.04,209.55 788.87,211.25"/>
    </edge>
    <edge id=":32_5" function="internal">
        <lane id=":32_5_0" index="0" speed="13.89" length="11.55" shape="787.92,208.20 798.91,204.66"/>
    </edge>
    <edge id=":33_0" function="internal">
        <lane id=":33_0_0" index="0" speed="13.89" length="10.23" shape="1605.23,438.73 1602.47,448.58"/>
        <lane id=":33_0_1" index="1" speed="13.89" length="10.23" shape="1602.13,437.94 1599.37,447.79"/>
        <lane id=":33_0_2" index="2" speed="13.89" length="10.23" shape="1599.03,437.15 1596.27,447.00"/>
    </edge>
    <edge id=":34_0" function="internal">
        <lane id=":34_0_0" index="0" speed="13.89" length="18.48" shape="1597.30,468.90 1592.88,486.69"/>
        <lane id=":34_0_1" index="1" speed="13.89" length="18.48" shape="1594.19,468.13 1589.77,485.95"/>
        <lane id=":34_0_2" index="2" speed="13.89" length="18.48" shape="1594.19,468.13 1592.35,473.33 1590.37,476.65 1588.42,479.98 1586.66,485.21"/>
    </edge>
    <edge id=":34_3" function="internal">
        <lane id=":34_3_0" index="0" speed="10.47" length="10.62" shape="1591.09,467.35 1588.70,471.43 1584.12,473.51 1583.25,473.52"/>
    </edge>
    <edge id=":34_9" function="internal">
        <lane id=":34_9_0" index="0" speed="10.47" length="15.08" shape="1583.25,473.52 1577.34,473.58 1568.38,471.65"/>
    </edge>
    <edge id=":34_4" function="internal">
        <lane id=":34_4_0" index="0" speed="6.69" length="9.88" shape="1569.27,468.58 1571.75,468.87 1573.76,468.14 1575.29,466.41 1576.34,463.66"/>
    </edge>
    <edge id=":34_5" function="internal">
        <lane id=":34_5_0" index="0" speed="7.45" length="11.77" shape="1571.71,481.65 1572.29,477.87 1571.92,474.94 1570.62,472.87 1568.38,471.65"/>
    </edge>
    <edge id=":34_6" function="internal">
        <lane id=":34_6_0" index="0" speed="13.89" length="18.54" shape="1571.71,481.65 1576.34,463.66"/>
        <lane id=":34_6_1" index="1" speed="13.89" length="18.54" shape="1574.83,482.39 1579.44,464.44"/>
        <lane id=":34_6_2" index="2" speed="13.89" length="18.54" shape="1577.94,483.13 1582.54,465.22"/>
    </edge>
    <edge id=":35_0" function="internal">
        <lane id=":35_0_0" index="0" speed="6.59" length="8.73" shape="539.50,111.85 540.55,113.91 542.05,115.20 544.00,115.71 546.41,115.45"/>
    </edge>
    <edge id=":35_1" function="internal">
        <lane id=":35_1_0" index="0" speed="13.89" length="10.59" shape="539.50,111.85 542.86,121.89"/>
    </edge>
    <edge id=":36_0" function="internal">
        <lane id=":36_0_0" index="0" speed="7.35" length="11.77" shape="523.99,70.56 524.88,71.02 526.03,72.89 527.45,76.18 529.13,80.88"/>
    </edge>
    <edge id=":37_0" function="internal">
        <lane id=":37_0_0" index="0" speed="13.89" length="9.21" shape="1468.37,584.60 1470.81,583.16 1471.74,580.77 1472.70,578.38 1475.21,576.96"/>
        <lane id=":37_0_1" index="1" speed="13.89" length="9.21" shape="1468.37,584.60 1470.71,583.69 1472.05,582.35 1473.38,581.01 1475.72,580.12"/>
        <lane id=":37_0_2" index="2" speed="13.89" length="9.21" shape="1468.37,584.60 1476.24,583.28"/>
    </edge>
    <edge id=":38_0" function="internal">
        <lane id=":38_0_0" index="0" speed="13.89" length="18.35" shape="529.06,469.82 515.75,457.19"/>
    </edge>
    <edge id=":38_1" function="internal">
        <lane id=":38_1_0" index="0" speed="8.93" length="15.89" shape="512.13,471.32 515.34,467.08 517.01,463.31 517.15,460.01 515.75,457.19"/>
    </edge>
    <edge id=":39_0" function="internal">
        <lane id=":39_0_0" index="0" speed="8.24" length="10.78" shape="461.77,522.72 463.68,522.91 465.82,522.17 468.20,520.49 470.81,517.88"/>
    </edge>
    <edge id=":39_1" function="internal">
        <lane id=":39_1_0" index="0" speed="13.89" length="10.10" shape="461.77,522.72 464.77,523.75 466.83,524.50 468.72,525.55 471.20,527.47"/>
        <lane id=":39_1_1" index="1" speed="13.89" length="10.10" shape="460.67,525.73 463.36,526.64 465.21,527.29 466.91,528.21 469.13,529.92"/>
    </edge>
    <edge id=":39a_0" function="internal">
        <lane id=":39a_0_0" index="0" speed="8.83" length="7.87" shape="455.52,517.10 456.34,518.90 456.99,520.18 457.94,521.13 459.64,521.94"/>
        <lane id=":39a_0_1" index="1" speed="10.25" length="7.87" shape="452.65,518.53 453.82,520.96 454.79,522.64 456.17,523.86 458.55,524.95"/>
    </edge>
    <edge id=":39a_2" function="internal">
        <lane id=":39a_2_0" index="0" speed="9.29" length="5.33" shape="453.41,521.83 455.21,521.26 456.53,521.09 457.85,521.33 459.64,521.94"/>
        <lane id=":39a_2_1" index="1" speed="7.59" length="5.33" shape="454.49,524.85 455.66,524.47 456.52,524.38 457.38,524.54 458.55,524.95"/>
    </edge>
    <edge id=":40_0" function="internal">
        <lane id=":40_0_0" index="0" allow="bus" speed="8.18" length="7.55" shape="480.86,551.42 478.44,551.53 476.46,551.92 474.94,552.59 473.86,553.56"/>
    </edge>
    <edge id=":40_1" function="internal">
        <lane id=":40_1_0" index="0" speed="9.60" length="7.68" shape="476.00,532.79 476.96,534.75 478.05,535.85 479.52,536.61 481.60,537.57"/>
    </edge>
    <edge id=":40_2" function="internal">
        <lane id=":40_2_0" index="0" speed="12.74" length="20.22" shape="476.00,532.79 477.59,538.61 477.76,544.01 476.52,548.99 473.86,553.56"/>
        <lane id=":40_2_1" index="1" speed="11.78" length="20.22" shape="473.01,533.93 474.39,538.92 474.57,543.54 473.55,547.76 471.33,551.60"/>
    </edge>
    <edge id=":41_0" function="internal">
        <lane id=":41_0_0" index="0" speed="8.92" length="5.63" shape="470.65,557.71 469.76,559.06 469.41,560.14 469.38,561.33 469.45,563.01"/>
    </edge>
    <edge id=":41_1" function="internal">
        <lane id=":41_1_0" index="0" speed="13.89" length="5.10" shape="470.65,557.71 469.56,558.83 468.60,559.37 467.57,559.84 466.27,560.77"/>
        <lane id=":41_1_1" index="1" speed="13.89" length="5.10" shape="468.12,555.75 467.14,556.73 466.26,557.18 465.32,557.56 464.15,558.37"/>
    </edge>
    <edge id=":42_0" function="internal">
        <lane id=":42_0_0" index="0" speed="8.20" length="8.53" shape="460.88,568.21 459.72,565.66 458.46,563.75 457.09,562.49 455.62,561.88"/>
        <lane id=":42_0_1" index="1" speed="9.53" length="11.75" shape="463.86,567.05 462.32,563.76 460.53,561.28 458.50,559.60 456.24,558.73"/>
    </edge>
    <edge id=":42_2" function="internal">
        <lane id=":42_2_0" index="0" speed="9.78" length="9.40" shape="466.12,560.90 464.41,561.89 462.09,562.38 459.16,562.38 455.62,561.88"/>
        <lane id=":42_2_1" index="1" speed="8.44" length="9.40" shape="464.00,558.50 462.91,559.05 461.25,559.28 459.03,559.17 456.24,558.73"/>
    </edge>
    <edge id=":43_0" function="internal">
        <lane id=":43_0_0" index="0" speed="6.87" length="9.42" shape="1465.49,1051.48 1467.12,1053.75 1468.95,1055.09 1470.98,1055.49 1473.20,1054.95"/>
        <lane id=":43_0_1" index="1" speed="7.69" length="12.03" shape="1465.49,1051.48 1467.79,1054.99 1470.05,1057.23 1472.28,1058.20 1474.48,1057.89"/>
    </edge>
    <edge id=":43_2" function="internal">
        <lane id=":43_2_0" index="0" speed="13.89" length="14.04" shape="1462.70,1053.04 1464.96,1056.65 1466.73,1059.02 1468.25,1061.50 1469.80,1065.42"/>
        <lane id=":43_2_1" index="1" speed="13.89" length="14.04" shape="1459.90,1054.59 1462.08,1058.04 1463.79,1060.30 1465.26,1062.66 1466.76,1066.41"/>
    </edge>
    <edge id=":43_4" function="internal">
        <lane id=":43_4_0" index="0" speed="13.89" length="17.40" shape="1456.44,1059.49 1459.91,1058.50 1463.58,1057.84 1467.88,1056.86 1473.20,1054.95"/>
    </edge>
    <edge id=":44_0" function="internal">
        <lane id=":44_0_0" index="0" allow="bus" speed="10.10" length="15.51" shape="1478.14,1073.88 1475.59,1075.83 1473.81,1078.75 1472.81,1082.64 1472.58,1087.49"/>
        <lane id=":44_0_1" index="1" allow="bus" speed="10.63" length="17.25" shape="1478.14,1073.88 1474.21,1076.43 1471.43,1079.57 1469.83,1083.29 1469.38,1087.58"/>
        <lane id=":44_0_2" index="2" allow="bus" speed="11.20" length="19.21" shape="1478.14,1073.88 1472.82,1077.03 1469.06,1080.38 1466.84,1083.93 1466.18,1087.68"/>
    </edge>
    <edge id=":44_3" function="internal">
        <lane id=":44_3_0" index="0" allow="bus" speed="13.89" length="22.34" shape="1476.71,1071.02 1471.46,1074.65 1468.55,1078.30 1465.72,1081.85 1460.74,1085.17"/>
        <lane id=":44_3_1" index="1" allow="bus" speed="13.89" length="22.34" shape="1475.27,1068.16 1469.50,1072.05 1466.11,1075.92 1462.94,1079.62 1457.83,1083.00"/>
    </edge>
    <edge id=":44_5" function="internal">
        <lane id=":44_5_0" index="0" speed="13.89" length="21.58" shape="1469.97,1065.94 1471.63,1071.79 1472.31,1076.21 1472.47,1080.88 1472.58,1087.49"/>
        <lane id=":44_5_1" index="1" speed="13.89" length="21.58" shape="1469.97,1065.94 1471.13,1071.81 1470.71,1076.27 1469.77,1080.97 1469.38,1087.58"/>
        <lane id=":44_5_2" index="2" speed="13.89" length="21.58" shape="1466.92,1066.92 1468.06,1072.72 1467.59,1076.98 1466.60,1081.39 1466.18,1087.68"/>
    </edge>
    <edge id=":44_8" function="internal">
        <lane id=":44_8_0" index="0" speed="10.18" length="21.38" shape="1466.92,1066.92 1468.16,1073.06 1467.54,1078.15 1465.07,1082.19 1460.74,1085.17"/>
    </edge>
    <edge id=":45_0" function="internal">
        <lane id=":45_0_0" index="0" speed="13.89" length="8.16" shape="389.29,509.57 391.59,510.19 393.27,510.23 394.95,510.25 397.28,510.80"/>
        <lane id=":45_0_1" index="1" speed="13.89" length="8.16" shape="389.29,509.57 391.44,510.66 392.74,511.74 394.06,512.80 396.22,513.82"/>
    </edge>
    <edge id=":46_0" function="internal">
        <lane id=":46_0_0" index="0" speed="6.65" length="9.89" shape="1336.83,402.10 1334.35,401.76 1332.34,402.46 1330.81,404.18 1329.75,406.94"/>
    </edge>
    <edge id=":46_1" function="internal">
        <lane id=":46_1_0" index="0" speed="13.89" length="12.55" shape="1336.83,402.10 1324.86,398.33"/>
    </edge>
    <edge id=":46_2" function="internal">
        <lane id=":46_2_0" index="0" speed="8.71" length="2.80" shape="1336.83,402.10 1334.47,400.59"/>
    </edge>
    <edge id=":46_6" function="internal">
        <lane id=":46_6_0" index="0" speed="8.71" length="13.48" shape="1334.47,400.59 1334.25,400.45 1332.86,397.49 1332.65,393.22 1333.63,387.63"/>
    </edge>
    <edge id=":46_3" function="internal">
        <lane id=":46_3_0" index="0" speed="7.35" length="12.37" shape="1325.84,395.29 1328.36,395.46 1330.50,394.24 1332.26,391.63 1333.63,387.63"/>
    </edge>
    <edge id=":46_4" function="internal">
        <lane id=":46_4_0" index="0" speed="13.89" length="12.52" shape="1325.84,395.29 1337.78,399.04"/>
    </edge>
    <edge id=":46_5" function="internal">
        <lane id=":46_5_0" index="0" speed="8.05" length="3.01" shape="1325.84,395.29 1328.46,396.78"/>
    </edge>
    <edge id=":46_7" function="internal">
        <lane id=":46_7_0" index="0" speed="8.05" length="10.68" shape="1328.46,396.78 1329.98,399.21 1330.41,402.60 1329.75,406.94"/>
    </edge>
    <edge id=":47_0" function="internal">
        <lane id=":47_0_0" index="0" speed="13.89" length="2.86" shape="1151.02,342.63 1150.21,342.36 1149.67,342.14 1149.12,341.96 1148.30,341.76"/>
    </edge>
    <edge id=":47_1" function="internal">
        <lane id=":47_1_0" index="0" speed="3.86" length="2.39" shape="1150.18,340.59 1150.43,339.98 1150.82,339.61 1151.34,339.48 1151.99,339.59"/>
    </edge>
    <edge id=":48_0" function="internal">
        <lane id=":48_0_0" index="0" speed="13.89" length="34.15" shape="1112.79,360.66 1098.13,329.82"/>
    </edge>
    <edge id=":48_1" function="internal">
        <lane id=":48_1_0" index="0" speed="11.89" length="28.91" shape="1112.79,360.66 1108.69,348.85 1107.32,339.83 1108.67,333.59 1109.36,333.01"/>
    </edge>
    <edge id=":48_4" function="internal">
        <lane id=":48_4_0" index="0" speed="11.89" length="4.44" shape="1109.36,333.01 1112.74,330.13"/>
    </edge>
    <edge id=":48_2" function="internal">
        <lane id=":48_2_0" index="0" speed="11.95" length="34.27" shape="1120.68,351.02 1114.76,351.75 1109.04,348.46 1103.49,341.15 1098.13,329.82"/>
    </edge>
    <edge id=":48_3" function="internal">
        <lane id=":48_3_0" index="0" speed="7.72" length="13.01" shape="1101.11,328.64 1102.60,330.66 1105.03,331.59 1108.41,331.41 1112.74,330.13"/>
    </edge>
    <edge id=":49_0" function="internal">
        <lane id=":49_0_0" index="0" speed="13.89" length="10.16" shape="1353.84,307.14 1355.88,297.19"/>
    </edge>
    <edge id=":50_0" function="internal">
        <lane id=":50_0_0" index="0" speed="7.72" length="12.54" shape="1024.72,143.91 1022.83,140.03 1020.77,137.50 1018.53,136.31 1016.11,136.47"/>
    </edge>
    <edge id=":50_1" function="internal">
        <lane id=":50_1_0" index="0" speed="13.89" length="21.18" shape="1020.69,122.75 1027.70,142.74"/>
    </edge>
    <edge id=":50_2" function="internal">
        <lane id=":50_2_0" index="0" speed="8.54" length="13.42" shape="1020.69,122.75 1021.81,127.72 1021.41,131.67 1019.51,134.58 1018.75,135.01"/>
    </edge>
    <edge id=":50_4" function="internal">
        <lane id=":50_4_0" index="0" speed="8.54" length="3.02" shape="1018.75,135.01 1016.11,136.47"/>
    </edge>
    <edge id=":50_3" function="internal">
        <lane id=":50_3_0" index="0" speed="9.00" length="17.43" shape="1015.11,133.43 1018.85,133.03 1022.20,134.45 1025.15,137.69 1027.70,142.74"/>
    </edge>
    <edge id=":51_0" function="internal">
        <lane id=":51_0_0" index="0" speed="6.57" length="9.08" shape="1444.97,435.72 1442.52,435.38 1440.54,435.90 1439.01,437.29 1437.94,439.54"/>
    </edge>
    <edge id=":51_1" function="internal">
        <lane id=":51_1_0" index="0" speed="13.89" length="14.37" shape="1444.97,435.72 1431.21,431.57"/>
    </edge>
    <edge id=":51_2" function="internal">
        <lane id=":51_2_0" index="0" speed="7.56" length="12.32" shape="1441.69,422.57 1441.13,426.29 1441.64,429.20 1443.22,431.33 1445.86,432.65"/>
    </edge>
    <edge id=":51_3" function="internal">
        <lane id=":51_3_0" index="0" speed="13.89" length="17.38" shape="1441.69,422.57 1437.94,439.54"/>
    </edge>
    <edge id=":51_4" function="internal">
        <lane id=":51_4_0" index="0" speed="8.26" length="15.71" shape="1441.69,422.57 1439.91,427.38 1437.56,430.49 1434.67,431.88 1431.21,431.57"/>
    </edge>
    <edge id=":51_5" function="internal">
        <lane id=":51_5_0" index="0" speed="13.89" length="14.31" shape="1432.16,428.52 1445.86,432.65"/>
    </edge>
    <edge id=":51_6" function="internal">
        <lane id=":51_6_0" index="0" speed="8.00" length="4.00" shape="1432.16,428.52 1435.68,430.19 1435.75,430.27"/>
    </edge>
    <edge id=":51_9" function="internal">
        <lane id=":51_9_0" index="0" speed="8.00" length="10.20" shape="1435.75,430.27 1437.81,432.58 1438.56,435.70 1437.94,439.54"/>
    </edge>
    <edge id=":51_7" function="internal">
        <lane id=":51_7_0" index="0" speed="6.51" length="9.03" shape="1434.89,438.59 1435.28,436.14 1434.80,434.16 1433.44,432.64 1431.21,431.57"/>
    </edge>
    <edge id=":51_8" function="internal">
        <lane id=":51_8_0" index="0" speed="8.05" length="14.17" shape="1434.89,438.59 1436.55,435.08 1438.94,432.92 1442.04,432.11 1445.86,432.65"/>
    </edge>
    <edge id=":52_0" function="internal">
        <lane id=":52_0_0" index="0" speed="7.26" length="11.04" shape="975.52,823.24 976.15,825.56 977.75,827.22 980.33,828.22 983.88,828.55"/>
    </edge>
    <edge id=":52_1" function="internal">
        <lane id=":52_1_0" index="0" speed="13.89" length="19.07" shape="964.88,830.15 983.88,828.55"/>
        <lane id=":52_1_1" index="1" speed="13.89" length="19.07" shape="964.88,833.35 983.88,831.75"/>
        <lane id=":52_1_2" index="2" speed="13.89" length="19.07" shape="964.88,833.35 983.88,834.95"/>
    </edge>
    <edge id=":53_0" function="internal">
        <lane id=":53_0_0" index="0" speed="8.04" length="9.44" shape="762.22,810.49 764.65,812.44 766.86,813.65 768.84,814.11 770.59,813.83"/>
    </edge>
    <edge id=":53_1" function="internal">
        <lane id=":53_1_0" index="0" speed="13.89" length="9.64" shape="762.38,818.75 764.92,817.51 766.49,816.31 768.06,815.11 770.59,813.83"/>
        <lane id=":53_1_1" index="1" speed="13.89" length="9.64" shape="763.53,821.74 766.08,820.49 767.66,819.29 769.24,818.08 771.78,816.80"/>
    </edge>
    <edge id=":54_0" function="internal">
        <lane id=":54_0_0" index="0" allow="bus" speed="13.89" length="11.42" shape="556.69,568.19 545.53,565.77"/>
    </edge>
    <edge id=":54_1" function="internal">
        <lane id=":54_1_0" index="0" speed="5.90" length="8.96" shape="546.40,561.91 548.90,562.39 550.70,561.85 551.81,560.28 552.22,557.69"/>
    </edge>
    <edge id=":54_2" function="internal">
        <lane id=":54_2_0" index="0" speed="13.89" length="11.36" shape="546.40,561.91 549.41,562.95 551.80,563.70 554.22,564.33 557.33,564.99"/>
    </edge>
    <edge id=":55m_0" function="internal">
        <lane id=":55m_0_0" index="0" allow="bus" speed="13.89" length="8.49" shape="1500.48,1059.24 1498.49,1060.70 1497.59,1062.34 1496.71,1064.00 1494.75,1065.54"/>
        <lane id=":55m_0_1" index="1" allow="bus" speed="13.89" length="8.49" shape="1500.48,1059.24 1493.32,1062.68"/>
        <lane id=":55m_0_2" index="2" allow="bus" speed="13.89" length="8.49" shape="1500.48,1059.24 1498.03,1059.82 1496.16,1059.48 1494.30,1059.17 1491.88,1059.82"/>
    </edge>
    <edge id=":56_0" function="internal">
        <lane id=":56_0_0" index="0" speed="13.89" length="8.18" shape="471.01,589.64 469.86,587.53 468.74,586.25 467.64,584.97 466.54,582.83"/>
        <lane id=":56_0_1" index="1" speed="13.89" length="8.18" shape="471.01,589.64 470.33,587.35 470.24,585.67 470.16,583.99 469.52,581.68"/>
    </edge>
    <edge id=":56m_0" function="internal">
        <lane id=":56m_0_0" index="0" speed="6.95" length="7.96" shape="414.31,516.75 416.19,517.09 417.96,516.76 419.63,515.75 421.21,514.08"/>
    </edge>
    <edge id=":56m_1" function="internal">
        <lane id=":56m_1_0" index="0" speed="13.89" length="9.09" shape="414.31,516.75 422.89,519.89"/>
        <lane id=":56m_1_1" index="1" speed="13.89" length="9.09" shape="413.26,519.77 421.76,522.89"/>
    </edge>
    <edge id=":57_0" function="internal">
        <lane id=":57_0_0" index="0" allow="bus" speed="13.89" length="17.76" shape="652.10,995.16 635.56,1001.66"/>
    </edge>
    <edge id=":57_1" function="internal">
        <lane id=":57_1_0" index="0" allow="bus" speed="9.17" length="5.09" shape="652.10,995.16 647.15,996.34"/>
    </edge>
    <edge id=":57_5" function="internal">
        <lane id=":57_5_0" index="0" allow="bus" speed="9.17" length="13.09" shape="647.15,996.34 646.88,996.41 642.59,995.97 639.21,993.86 636.75,990.07"/>
    </edge>
    <edge id=":57_2" function="internal">
        <lane id=":57_2_0" index="0" speed="7.07" length="10.48" shape="642.99,987.38 644.54,990.18 646.40,991.92 648.55,992.57 650.99,992.16"/>
    </edge>
    <edge id=":57_3" function="internal">
        <lane id=":57_3_0" index="0" speed="9.00" length="18.34" shape="642.99,987.38 644.03,991.86 643.15,995.73 640.32,999.00 635.56,1001.66"/>
    </edge>
    <edge id=":57_4" function="internal">
        <lane id=":57_4_0" index="0" speed="13.89" length="17.88" shape="634.35,998.70 650.99,992.16"/>
    </edge>
    <edge id=":59_0" function="internal">
        <lane id=":59_0_0" index="0" allow="bus" speed="13.89" length="8.40" shape="882.39,625.29 884.90,625.20 886.61,624.38 888.31,623.56 890.82,623.49"/>
        <lane id=":59_0_1" index="1" speed="13.89" length="8.40" shape="882.39,625.29 890.27,626.64"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" speed="8.11" length="7.81" shape="286.03,145.10 284.60,139.49 285.25,137.58"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" speed="8.11" length="12.84" shape="285.25,137.58 285.86,135.81 289.82,134.07 296.47,134.27"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" speed="5.66" length="9.25" shape="296.00,137.43 293.22,137.40 291.60,138.27 291.14,140.06 291.84,142.75"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" speed="13.29" length="23.94" shape="277.00,122.19 279.78,126.64 283.95,130.14 289.51,132.68 296.47,134.27"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" speed="13.89" length="25.39" shape="277.00,122.19 279.88,126.69 284.44,132.46 289.00,138.23 291.84,142.75"/>
    </edge>
    <edge id=":60_0" function="internal">
        <lane id=":60_0_0" index="0" speed="13.89" length="7.99" shape="919.28,631.68 927.15,633.08"/>
    </edge>
    <edge id=":61_0" function="internal">
        <lane id=":61_0_0" index="0" allow="bus" speed="13.89" length="11.54" shape="939.04,638.61 927.69,636.48"/>
    </edge>
    <edge id=":61_1" function="internal">
        <lane id=":61_1_0" index="0" allow="bus" speed="9.65" length="1.93" shape="939.04,638.61 937.50,637.71 937.41,637.59"/>
    </edge>
    <edge id=":61_2" function="internal">
        <lane id=":61_2_0" index="0" allow="bus" speed="3.65" length="1.44" shape="939.04,638.61 938.03,637.58"/>
    </edge>
    <edge id=":61_5" function="internal">
        <lane id=":61_5_0" index="0" allow="bus" speed="9.65" length="10.64" shape="937.41,637.59 935.93,635.66 934.34,632.46 932.72,628.11"/>
    </edge>
    <edge id=":61_6" function="internal">
        <lane id=":61_6_0" index="0" allow="bus" speed="3.65" length="3.23" shape="938.03,637.58 937.81,636.71 938.36,636.01 939.70,635.48"/>
    </edge>
    <edge id=":61_3" function="internal">
        <lane id=":61_3_0" index="0" speed="5.69" length="9.21" shape="928.25,633.28 931.00,633.40 932.66,632.58 933.23,630.82 932.72,628.11"/>
    </edge>
    <edge id=":61_4" function="internal">
        <lane id=":61_4_0" index="0" speed="13.89" length="11.66" shape="928.25,633.28 939.70,635.48"/>
    </edge>
    <edge id=":62_0" function="internal">
        <lane id=":62_0_0" index="0" allow="bus" speed="6.52" length="8.47" shape="971.91,644.04 969.68,644.56 968.09,645.66 967.13,647.34 966.81,649.62"/>
    </edge>
    <edge id=":62_1" function="internal">
        <lane id=":62_1_0" index="0" allow="bus" speed="13.89" length="10.04" shape="971.91,644.04 968.95,644.28 966.90,644.31 964.87,644.07 961.96,643.48"/>
    </edge>
    <edge id=":62_2" function="internal">
        <lane id=":62_2_0" index="0" allow="bus" speed="3.66" length="1.45" shape="971.91,644.04 970.64,643.35"/>
    </edge>
    <edge id=":62_6" function="internal">
        <lane id=":62_6_0" index="0" allow="bus" speed="3.66" length="3.26" shape="970.64,643.35 970.16,642.58 970.49,641.74 971.62,640.83"/>
    </edge>
    <edge id=":62_3" function="internal">
        <lane id=":62_3_0" index="0" speed="13.89" length="9.07" shape="962.62,640.35 965.26,640.88 967.09,641.10 968.94,641.06 971.62,640.83"/>
    </edge>
    <edge id=":62_4" function="internal">
        <lane id=":62_4_0" index="0" speed="7.69" length="2.19" shape="962.62,640.35 964.45,641.27 964.54,641.39"/>
    </edge>
    <edge id=":62_5" function="internal">
        <lane id=":62_5_0" index="0" allow="bus" speed="3.65" length="1.44" shape="962.62,640.35 963.63,641.39"/>
    </edge>
    <edge id=":62_7" function="internal">
        <lane id=":62_7_0" index="0" speed="7.69" length="8.74" shape="964.54,641.39 965.76,643.12 966.55,645.90 966.81,649.62"/>
    </edge>
    <edge id=":62_8" function="internal">
        <lane id=":62_8_0" index="0" allow="bus" speed="3.65" length="3.23" shape="963.63,641.39 963.86,642.25 963.30,642.95 961.96,643.48"/>
    </edge>
    <edge id=":63_0" function="internal">
        <lane id=":63_0_0" index="0" allow="bus" speed="13.89" length="8.19" shape="877.61,627.74 869.51,626.55"/>
    </edge>
    <edge id=":63_1" function="internal">
        <lane id=":63_1_0" index="0" speed="10.50" length="15.85" shape="870.56,611.07 872.63,616.77 874.58,620.91 876.42,623.52 878.15,624.57"/>
    </edge>
    <edge id=":63_2" function="internal">
        <lane id=":63_2_0" index="0" speed="13.89" length="8.33" shape="869.91,623.38 878.15,624.57"/>
    </edge>
    <edge id=":64_0" function="internal">
        <lane id=":64_0_0" index="0" allow="bus" speed="13.89" length="8.40" shape="1086.20,630.21 1088.61,629.49 1090.05,628.26 1091.48,627.03 1093.90,626.33"/>
        <lane id=":64_0_1" index="1" speed="13.89" length="8.40" shape="1086.20,630.21 1094.16,629.52"/>
    </edge>
    <edge id=":65_0" function="internal">
        <lane id=":65_0_0" index="0" speed="13.89" length="8.00" shape="1117.70,627.61 1125.67,626.98"/>
    </edge>
    <edge id=":66_0" function="internal">
        <lane id=":66_0_0" index="0" speed="9.66" length="22.45" shape="1157.69,640.82 1157.16,633.82 1158.52,628.64 1161.77,625.27 1166.92,623.71"/>
    </edge>
    <edge id=":66_1" function="internal">
        <lane id=":66_1_0" index="0" allow="bus" speed="13.89" length="17.10" shape="1167.26,626.89 1150.23,628.45"/>
    </edge>
    <edge id=":66_2" function="internal">
        <lane id=":66_2_0" index="0" speed="13.89" length="17.04" shape="1149.94,625.12 1166.92,623.71"/>
    </edge>
    <edge id=":68_0" function="internal">
        <lane id=":68_0_0" index="0" allow="bus" speed="13.89" length="11.30" shape="1219.23,621.34 1207.99,622.56"/>
    </edge>
    <edge id=":68_1" function="internal">
        <lane id=":68_1_0" index="0" speed="6.04" length="9.07" shape="1207.65,619.38 1210.15,618.74 1211.64,617.48 1212.12,615.58 1211.58,613.06"/>
    </edge>
    <edge id=":68_2" function="internal">
        <lane id=":68_2_0" index="0" speed="13.89" length="11.30" shape="1207.65,619.38 1218.88,618.16"/>
    </edge>
    <edge id=":7_0" function="internal">
        <lane id=":7_0_0" index="0" speed="6.48" length="9.03" shape="394.49,122.85 393.44,120.60 391.92,119.24 389.94,118.77 387.49,119.18"/>
    </edge>
    <edge id=":7_1" function="internal">
        <lane id=":7_1_0" index="0" speed="7.39" length="11.73" shape="394.49,122.85 393.69,119.05 393.86,116.09 395.00,113.96 397.12,112.68"/>
    </edge>
    <edge id=":7_2" function="internal">
        <lane id=":7_2_0" index="0" speed="13.89" length="11.18" shape="398.13,115.74 387.49,119.18"/>
    </edge>
    <edge id=":7_3" function="internal">
        <lane id=":7_3_0" index="0" speed="13.89" length="11.15" shape="386.52,116.14 397.12,112.68"/>
    </edge>
    <edge id=":70_0" function="internal">
        <lane id=":70_0_0" index="0" allow="bus" speed="13.89" length="11.48" shape="1288.11,613.88 1276.70,615.14"/>
    </edge>
    <edge id=":70_1" function="internal">
        <lane id=":70_1_0" index="0" speed="5.89" length="9.11" shape="1282.80,605.36 1282.60,607.99 1283.35,609.75 1285.05,610.65 1287.69,610.67"/>
    </edge>
    <edge id=":70_2" function="internal">
        <lane id=":70_2_0" index="0" speed="13.89" length="11.40" shape="1276.36,611.96 1287.69,610.67"/>
    </edge>
    <edge id=":71_0" function="internal">
        <lane id=":71_0_0" index="0" allow="bus" speed="13.89" length="8.39" shape="1312.29,607.43 1314.67,606.61 1316.06,605.33 1317.45,604.05 1319.84,603.27"/>
        <lane id=":71_0_1" index="1" speed="13.89" length="8.39" shape="1312.29,607.43 1320.21,606.45"/>
    </edge>
    <edge id=":72_0" function="internal">
        <lane id=":72_0_0" index="0" speed="13.89" length="8.00" shape="1346.90,603.32 1354.85,602.40"/>
    </edge>
    <edge id=":73_0" function="internal">
        <lane id=":73_0_0" index="0" allow="bus" speed="13.89" length="15.38" shape="1395.39,600.55 1380.17,602.81"/>
    </edge>
    <edge id=":73_1" function="internal">
        <lane id=":73_1_0" index="0" speed="5.72" length="9.19" shape="1390.28,592.16 1389.83,594.85 1390.43,596.61 1392.10,597.45 1394.83,597.35"/>
    </edge>
    <edge id=":73_2" function="internal">
        <lane id=":73_2_0" index="0" speed="8.79" length="11.85" shape="1379.78,599.59 1382.12,598.86 1384.14,597.21 1385.85,594.66 1387.23,591.20"/>
    </edge>
    <edge id=":73_3" function="internal">
        <lane id=":73_3_0" index="0" speed="13.89" length="15.21" shape="1379.78,599.59 1394.83,597.35"/>
    </edge>
    <edge id=":78_0" function="internal">
        <lane id=":78_0_0" index="0" speed="12.27" length="20.36" shape="1442.89,1099.70 1436.78,1095.55 1431.70,1092.88 1427.66,1091.69 1424.65,1091.98"/>
    </edge>
    <edge id=":78_1" function="internal">
        <lane id=":78_1_0" index="0" speed="13.89" length="35.36" shape="1442.89,1099.70 1434.65,1092.71 1428.76,1085.64 1425.21,1078.47 1424.01,1071.22"/>
        <lane id=":78_1_1" index="1" speed="13.89" length="31.86" shape="1444.79,1097.12 1437.12,1090.69 1431.63,1084.33 1428.33,1078.03 1427.21,1071.80"/>
        <lane id=":78_1_2" index="2" speed="13.89" length="28.36" shape="1446.69,1094.55 1439.59,1088.67 1434.50,1083.02 1431.45,1077.59 1430.41,1072.38"/>
    </edge>
    <edge id=":78_4" function="internal">
        <lane id=":78_4_0" index="0" speed="13.89" length="24.32" shape="1448.03,1090.26 1441.69,1090.01 1436.65,1089.54 1431.47,1089.86 1424.65,1091.98"/>
        <lane id=":78_4_1" index="1" speed="13.89" length="24.32" shape="1447.94,1087.06 1441.49,1086.82 1436.20,1086.38 1430.64,1086.77 1423.42,1089.02"/>
    </edge>
    <edge id=":78_6" function="internal">
        <lane id=":78_6_0" index="0" speed="13.89" length="18.40" shape="1437.18,1076.19 1433.76,1080.77 1431.34,1084.00 1428.41,1086.53 1423.42,1089.02"/>
        <lane id=":78_6_1" index="1" speed="13.89" length="18.40" shape="1434.69,1074.18 1431.57,1078.40 1429.40,1081.40 1426.75,1083.76 1422.20,1086.07"/>
    </edge>
    <edge id=":78_8" function="internal">
        <lane id=":78_8_0" index="0" allow="bus" speed="8.97" length="12.72" shape="1420.97,1083.11 1422.32,1081.89 1423.27,1079.50 1423.83,1075.94 1424.01,1071.22"/>
    </edge>
    <edge id=":78_9" function="internal">
        <lane id=":78_9_0" index="0" allow="bus" speed="13.89" length="17.36" shape="1420.97,1083.11 1424.88,1081.66 1429.23,1080.06 1433.32,1078.12 1436.49,1075.63"/>
    </edge>
    <edge id=":78_10" function="internal">
        <lane id=":78_10_0" index="0" allow="bus" speed="3.65" length="2.34" shape="1420.97,1083.11 1422.39,1083.39 1423.06,1083.97"/>
    </edge>
    <edge id=":78_11" function="internal">
        <lane id=":78_11_0" index="0" allow="bus" speed="3.65" length="2.34" shape="1423.06,1083.97 1423.00,1084.87 1422.20,1086.07"/>
    </edge>
    <edge id=":79_0" function="internal">
        <lane id=":79_0_0" index="0" speed="8.35" length="16.43" shape="1176.27,824.05 1181.25,823.31 1184.67,821.47 1186.52,818.53 1186.81,814.50"/>
    </edge>
    <edge id=":79_1" function="internal">
        <lane id=":79_1_0" index="0" speed="13.89" length="19.01" shape="1176.27,824.05 1195.23,823.30"/>
        <lane id=":79_1_1" index="1" speed="13.89" length="19.01" shape="1176.38,827.25 1195.38,826.50"/>
        <lane id=":79_1_2" index="2" speed="13.89" length="19.01" shape="1176.49,830.45 1195.53,829.70"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" speed="13.89" length="8.17" shape="565.25,796.58 566.47,798.69 567.79,799.85 569.12,801.01 570.36,803.10"/>
        <lane id=":8_0_1" index="1" speed="13.89" length="8.17" shape="565.25,796.58 565.99,798.84 566.31,800.45 566.63,802.06 567.40,804.31"/>
        <lane id=":8_0_2" index="2" speed="13.89" length="8.17" shape="562.27,797.75 563.02,800.03 563.34,801.65 563.67,803.27 564.44,805.53"/>
    </edge>
    <edge id=":81_0" function="internal">
        <lane id=":81_0_0" index="0" allow="bus" speed="6.62" length="9.03" shape="853.28,927.05 852.01,924.95 850.37,923.72 848.34,923.36 845.94,923.87"/>
    </edge>
    <edge id=":81_1" function="internal">
        <lane id=":81_1_0" index="0" speed="13.89" length="21.75" shape="853.28,927.05 844.92,906.97"/>
    </edge>
    <edge id=":81_2" function="internal">
        <lane id=":81_2_0" index="0" speed="6.95" length="10.59" shape="858.95,916.93 856.70,918.33 855.50,920.27 855.34,922.76 856.23,925.80"/>
    </edge>
    <edge id=":81_3" function="internal">
        <lane id=":81_3_0" index="0" allow="bus" speed="13.89" length="14.76" shape="858.95,916.93 855.62,918.56 852.47,920.46 849.30,922.32 845.94,923.87"/>
    </edge>
    <edge id=":81_4" function="internal">
        <lane id=":81_4_0" index="0" speed="8.84" length="17.06" shape="858.95,916.93 856.33,917.01 853.60,915.15 850.77,911.37 847.84,905.67"/>
    </edge>
    <edge id=":81_5" function="internal">
        <lane id=":81_5_0" index="0" speed="8.11" length="15.37" shape="844.83,920.87 846.87,919.26 847.56,916.40 846.91,912.31 844.92,906.97"/>
    </edge>
    <edge id=":81_6" function="internal">
        <lane id=":81_6_0" index="0" speed="8.10" length="3.26" shape="844.83,920.87 848.02,920.19"/>
    </edge>
    <edge id=":81_7" function="internal">
        <lane id=":81_7_0" index="0" speed="8.10" length="10.75" shape="848.02,920.19 848.56,920.07 851.70,920.62 854.26,922.54 856.23,925.80"/>
    </edge>
    <edge id=":82_0" function="internal">
        <lane id=":82_0_0" index="0" allow="bus" speed="6.04" length="9.07" shape="785.85,616.04 783.27,616.08 781.53,616.98 780.64,618.71 780.59,621.30"/>
    </edge>
    <edge id=":82_1" function="internal">
        <lane id=":82_1_0" index="0" allow="bus" speed="13.89" length="12.37" shape="785.85,616.04 773.62,614.15"/>
    </edge>
    <edge id=":82_2" function="internal">
        <lane id=":82_2_0" index="0" speed="13.89" length="12.11" shape="774.29,611.02 786.25,612.86"/>
    </edge>
    <edge id=":82_3" function="internal">
        <lane id=":82_3_0" index="0" speed="8.76" length="2.56" shape="774.29,611.02 776.62,612.07"/>
    </edge>
    <edge id=":82_4" function="internal">
        <lane id=":82_4_0" index="0" speed="8.76" length="10.27" shape="776.62,612.07 778.44,614.13 779.77,617.21 780.59,621.30"/>
    </edge>
    <edge id=":84_0" function="internal">
        <lane id=":84_0_0" index="0" allow="bus" speed="13.89" length="8.39" shape="562.30,565.99 564.81,565.98 566.55,565.22 568.27,564.46 570.78,564.48"/>
        <lane id=":84_0_1" index="1" speed="13.89" length="8.39" shape="562.30,565.99 570.11,567.61"/>
    </edge>
    <edge id=":85_0" function="internal">
        <lane id=":85_0_0" index="0" speed="13.89" length="8.00" shape="598.61,573.74 606.44,575.41"/>
    </edge>
    <edge id=":86_0" function="internal">
        <lane id=":86_0_0" index="0" speed="13.89" length="10.95" shape="568.81,390.20 565.85,389.23 563.56,388.70 561.22,388.40 558.11,388.10"/>
    </edge>
    <edge id=":86_1" function="internal">
        <lane id=":86_1_0" index="0" speed="8.37" length="7.74" shape="568.81,390.20 566.70,388.89 565.26,386.72 564.60,384.16"/>
    </edge>
    <edge id=":86_3" function="internal">
        <lane id=":86_3_0" index="0" speed="8.37" length="4.37" shape="564.60,384.16 564.48,383.69 564.37,379.81"/>
    </edge>
    <edge id=":86_2" function="internal">
        <lane id=":86_2_0" index="0" speed="6.40" length="9.04" shape="558.43,384.91 560.92,384.81 562.74,383.92 563.89,382.25 564.37,379.81"/>
    </edge>
    <edge id=":87_0" function="internal">
        <lane id=":87_0_0" index="0" speed="13.89" length="3.00" shape="985.90,877.80 985.15,874.90"/>
    </edge>
    <edge id=":87_1" function="internal">
        <lane id=":87_1_0" index="0" speed="13.89" length="3.21" shape="985.90,877.80 985.82,876.87 985.99,876.22 986.16,875.57 986.12,874.63"/>
    </edge>
    <edge id=":9_0" function="internal">
        <lane id=":9_0_0" index="0" speed="9.95" length="16.74" shape="583.57,872.92 581.46,869.48 578.47,867.11 574.58,865.81 569.79,865.59"/>
    </edge>
    <edge id=":9_1" function="internal">
        <lane id=":9_1_0" index="0" speed="13.89" length="35.64" shape="586.52,871.68 572.02,839.11"/>
        <lane id=":9_1_1" index="1" speed="13.89" length="35.64" shape="589.46,870.43 574.98,837.89"/>
    </edge>
    <edge id=":9_3" function="internal">
        <lane id=":9_3_0" index="0" speed="5.89" length="9.10" shape="596.88,862.80 594.29,863.31 592.80,864.50 592.38,866.37 593.06,868.92"/>
    </edge>
    <edge id=":9_4" function="internal">
        <lane id=":9_4_0" index="0" speed="13.89" length="27.23" shape="596.88,862.80 569.79,865.59"/>
        <lane id=":9_4_1" index="1" speed="13.89" length="27.23" shape="596.70,859.60 569.61,862.39"/>
    </edge>
    <edge id=":9_6" function="internal">
        <lane id=":9_6_0" index="0" speed="13.27" length="8.42" shape="596.51,856.41 590.08,855.53 588.42,854.55"/>
    </edge>
    <edge id=":9_16" function="internal">
        <lane id=":9_16_0" index="0" speed="13.27" length="21.90" shape="588.42,854.55 584.34,852.15 579.31,846.27 574.98,837.89"/>
    </edge>
    <edge id=":9_7" function="internal">
        <lane id=":9_7_0" index="0" speed="10.31" length="18.11" shape="583.23,834.48 585.83,839.59 588.80,843.17 592.16,845.23 595.90,845.77"/>
    </edge>
    <edge id=":9_8" function="internal">
        <lane id=":9_8_0" index="0" speed="13.89" length="35.85" shape="583.23,834.48 586.89,845.07 589.55,855.18 591.50,863.55 593.06,868.92"/>
    </edge>
    <edge id=":9_9" function="internal">
        <lane id=":9_9_0" index="0" speed="11.15" length="15.09" shape="580.27,835.70 583.40,845.97 583.29,850.32"/>
        <lane id=":9_9_1" index="1" speed="10.15" length="0.29" shape="577.31,836.92 577.40,837.20"/>
    </edge>
    <edge id=":9_17" function="internal">
        <lane id=":9_17_0" index="0" speed="11.15" length="20.63" shape="583.29,850.32 583.19,854.24 578.85,859.90 569.61,862.39"/>
        <lane id=":9_17_1" index="0" speed="10.15" length="29.07" shape="577.40,837.20 580.02,845.42 580.15,852.33 576.88,857.10 569.42,859.20"/>
    </edge>
    <edge id=":9_11" function="internal">
        <lane id=":9_11_0" index="0" speed="6.18" length="10.07" shape="568.67,846.45 571.21,845.85 572.62,844.43 572.89,842.18 572.02,839.11"/>
    </edge>
    <edge id=":9_12" function="internal">
        <lane id=":9_12_0" index="0" speed="13.89" length="27.37" shape="568.67,846.45 595.90,845.77"/>
        <lane id=":9_12_1" index="1" speed="13.89" length="27.37" shape="568.85,849.65 596.08,848.96"/>
        <lane id=":9_12_2" index="2" speed="13.89" length="27.37" shape="568.85,849.65 577.00,849.80 582.56,850.88 588.12,851.98 596.27,852.16"/>
    </edge>
    <edge id=":9_15" function="internal">
        <lane id=":9_15_0" index="0" speed="13.42" length="17.58" shape="569.04,852.84 576.85,853.46 583.45,856.35 585.29,858.11"/>
    </edge>
    <edge id=":9_18" function="internal">
        <lane id=":9_18_0" index="0" speed="13.42" length="13.45" shape="585.29,858.11 588.85,861.50 593.06,868.92"/>
    </edge>

    <edge id="1" from="1b" to="1" priority="-1" spreadType="center">
        <lane id="1_0" index="0" speed="13.89" length="0.20" shape="1492.63,842.77 1492.81,842.85"/>
        <lane id="1_1" index="1" speed="13.89" length="0.20" shape="1491.38,845.72 1491.56,845.80"/>
    </edge>
    <edge id="10" from="7" to="6" priority="-1" shape="392.38,115.94 381.44,119.44 326.69,136.88 308.06,137.57 288.25,134.69">
        <lane id="10_0" index="0" speed="13.89" length="94.63" shape="387.49,119.18 381.93,120.96 326.97,138.47 307.97,139.17 296.00,137.43"/>
    </edge>
    <edge id="103" from="19" to="12" priority="-1">
        <lane id="103_0" index="0" speed="13.89" length="137.89" shape="377.09,365.16 323.00,238.33"/>
        <lane id="103_1" index="1" speed="13.89" length="137.89" shape="380.03,363.91 325.94,237.07"/>
    </edge>
    <edge id="104" from="11" to="12" priority="-1" spreadType="center" shape="307.00,180.13 324.00,220.88">
        <lane id="104_0" index="0" speed="13.89" length="37.84" shape="308.48,179.51 323.04,214.43"/>
        <lane id="104_1" index="1" speed="13.89" length="37.84" shape="305.52,180.75 320.09,215.67"/>
    </edge>
    <edge id="109[0]" from="70" to="71" priority="-1">
        <lane id="109[0]_0" index="0" speed="13.89" length="24.82" shape="1287.69,610.67 1312.29,607.43"/>
    </edge>
    <edge id="109[1][0]+20003" from="71" to="72" priority="-1">
        <lane id="109[1][0]+20003_0" index="0" allow="bus" speed="13.89" length="26.88" shape="1319.84,603.27 1346.53,600.14"/>
        <lane id="109[1][0]+20003_1" index="1" speed="13.89" length="26.88" shape="1320.21,606.45 1346.90,603.32"/>
    </edge>
    <edge id="109[1][1]" from="72" to="73" priority="-1">
        <lane id="109[1][1]_0" index="0" speed="13.89" length="25.09" shape="1354.85,602.40 1379.78,599.59"/>
    </edge>
    <edge id="11" from="8" to="9" priority="-1" spreadType="center" shape="566.25,801.50 582.19,840.38">
        <lane id="11_0" index="0" speed="13.89" length="33.92" shape="570.36,803.10 583.23,834.48"/>
        <lane id="11_1" index="1" speed="13.89" length="33.92" shape="567.40,804.31 580.27,835.70"/>
        <lane id="11_2" index="2" speed="13.89" length="33.92" shape="564.44,805.53 577.31,836.92"/>
    </edge>
    <edge id="110" from="73" to="70" priority="-1">
        <lane id="110_0" index="0" allow="bus" speed="13.89" length="92.72" shape="1380.17,602.81 1288.11,613.88"/>
    </edge>
    <edge id="113" from="27" to="34" priority="-1" shape="1559.06,566.13 1581.69,474.63">
        <lane id="113_0" index="0" speed="13.89" length="80.38" shape="1552.42,559.65 1571.71,481.65"/>
        <lane id="113_1" index="1" speed="13.89" length="80.38" shape="1555.53,560.42 1574.83,482.39"/>
        <lane id="113_2" index="2" speed="13.89" length="80.38" shape="1558.63,561.19 1577.94,483.13"/>
    </edge>
    <edge id="114" from="78" to="114-end" priority="-1">
        <lane id="114_0" index="0" speed="13.89" length="693.70" shape="1424.65,1091.98 783.81,1357.58"/>
        <lane id="114_1" index="1" speed="13.89" length="693.70" shape="1423.42,1089.02 782.59,1354.62"/>
        <lane id="114_2" index="2" speed="13.89" length="693.70" shape="1422.20,1086.07 781.36,1351.67"/>
    </edge>
    <edge id="115" from="27" to="73" priority="-1">
        <lane id="115_0" index="0" allow="bus" speed="13.89" length="149.42" shape="1542.74,575.82 1395.39,600.55"/>
    </edge>
    <edge id="116" from="73" to="37" priority="-1">
        <lane id="116_0" index="0" speed="13.89" length="74.64" shape="1394.83,597.35 1468.37,584.60"/>
    </edge>
    <edge id="117" from="51" to="34" priority="-1">
        <lane id="117_0" index="0" speed="13.89" length="128.54" shape="1445.86,432.65 1569.27,468.58"/>
    </edge>
    <edge id="118" from="34" to="51" priority="-1">
        <lane id="118_0" index="0" speed="13.89" length="128.54" shape="1568.38,471.65 1444.97,435.72"/>
    </edge>
    <edge id="119" from="51" to="73" priority="-1">
        <lane id="119_0" index="0" speed="13.89" length="159.89" shape="1437.94,439.54 1390.28,592.16"/>
    </edge>
    <edge id="12" from="10" to="9" priority="-1" spreadType="center" shape="610.57,929.48 586.00,870.44">
        <lane id="12_0" index="0" speed="13.89" length="58.61" shape="606.08,927.02 583.57,872.92"/>
        <lane id="12_1" index="1" speed="13.89" length="58.61" shape="609.03,925.79 586.52,871.68"/>
        <lane id="12_2" index="2" speed="13.89" length="58.61" shape="611.99,924.56 589.46,870.43"/>
    </edge>
    <edge id="120" from="73" to="51" priority="-1">
        <lane id="120_0" index="0" speed="13.89" length="159.89" shape="1387.23,591.20 1434.89,438.59"/>
    </edge>
    <edge id="121" from="114-end" to="78" priority="-2">
        <lane id="121_0" index="0" allow="bus" speed="13.89" length="693.70" shape="780.14,1348.71 1420.97,1083.11"/>
    </edge>
    <edge id="122" from="79" to="0" priority="-1" spreadType="center" shape="1195.38,826.50 1289.81,822.19 1357.38,817.69 1365.31,817.25 1407.50,816.25">
        <lane id="122_0" index="0" speed="13.89" length="211.92" shape="1195.23,823.30 1289.63,818.99 1357.17,814.50 1365.18,814.05 1406.95,813.06"/>
        <lane id="122_1" index="1" speed="13.89" length="211.92" shape="1195.38,826.50 1289.81,822.19 1357.38,817.69 1365.31,817.25 1407.02,816.26"/>
        <lane id="122_2" index="2" speed="13.89" length="211.92" shape="1195.53,829.70 1289.99,825.39 1357.59,820.88 1365.44,820.45 1407.10,819.46"/>
    </edge>
    <edge id="124" from="204c" to="78" priority="-2">
        <lane id="124_0" index="0" speed="13.89" length="26.37" shape="1453.73,1055.66 1437.18,1076.19"/>
        <lane id="124_1" index="1" speed="13.89" length="26.37" shape="1451.24,1053.65 1434.69,1074.18"/>
    </edge>
    <edge id="125" from="44" to="78" priority="-1" spreadType="center" shape="1466.46,1077.74 1463.36,1082.18 1449.60,1088.61 1434.30,1089.05">
        <lane id="125_0" index="0" speed="13.89" length="12.30" shape="1460.74,1085.17 1449.98,1090.20 1448.03,1090.26"/>
        <lane id="125_1" index="1" speed="13.89" length="12.30" shape="1457.83,1083.00 1449.22,1087.02 1447.94,1087.06"/>
    </edge>
    <edge id="127" from="56" to="42" priority="-1" spreadType="center">
        <lane id="127_0" index="0" speed="13.89" length="15.68" shape="466.54,582.83 460.88,568.21"/>
        <lane id="127_1" index="1" speed="13.89" length="15.68" shape="469.52,581.68 463.86,567.05"/>
    </edge>
    <edge id="13" from="6" to="11" priority="-1" spreadType="center" shape="291.56,142.07 300.50,164.13">
        <lane id="13_0" index="0" speed="13.89" length="23.07" shape="291.84,142.75 300.50,164.13"/>
    </edge>
    <edge id="131" from="131-begin" to="51" priority="-1" spreadType="center" shape="1518.38,105.50 1511.69,168.13 1508.00,182.25 1482.88,267.50 1441.69,422.57">
        <lane id="131_0" index="0" speed="13.89" length="326.90" shape="1518.38,105.50 1511.69,168.13 1508.00,182.25 1482.88,267.50 1441.69,422.57"/>
    </edge>
    <edge id="133" from="133-begin" to="26" priority="-1">
        <lane id="133_0" index="0" speed="13.89" length="157.17" shape="1759.84,531.87 1607.68,571.23"/>
    </edge>
    <edge id="134" from="27" to="26" priority="-1" shape="1573.40,576.94 1597.26,572.13">
        <lane id="134_0" index="0" speed="13.89" length="11.31" shape="1578.09,574.36 1589.17,572.13"/>
    </edge>
    <edge id="134b" from="26" to="133-begin" priority="-1">
        <lane id="134b_0" index="0" speed="13.89" length="157.17" shape="1606.88,568.14 1759.04,528.77"/>
    </edge>
    <edge id="135" from="135-begin" to="81" priority="-1">
        <lane id="135_0" index="0" speed="13.89" length="187.20" shape="926.41,1099.38 853.28,927.05"/>
    </edge>
    <edge id="136" from="81" to="135-begin" priority="-1">
        <lane id="136_0" index="0" speed="13.89" length="187.20" shape="856.23,925.80 929.35,1098.12"/>
    </edge>
    <edge id="137" from="137-begin" to="57" priority="-1">
        <lane id="137_0" index="0" speed="13.89" length="192.62" shape="456.20,1071.96 634.35,998.70"/>
    </edge>
    <edge id="138" from="57" to="137-begin" priority="-1">
        <lane id="138_0" index="0" speed="13.89" length="192.62" shape="635.56,1001.66 457.42,1074.92"/>
    </edge>
    <edge id="14" from="12" to="6" priority="-1" spreadType="center" shape="316.50,217.19 285.25,143.25">
        <lane id="14_0" index="0" speed="13.89" length="78.26" shape="316.50,217.19 286.03,145.10"/>
    </edge>
    <edge id="15" from="13" to="12" priority="-1">
        <lane id="15_0" index="0" speed="13.89" length="91.43" shape="423.55,242.92 332.97,230.47"/>
    </edge>
    <edge id="153" from="31" to="63" priority="-1" spreadType="center" shape="750.88,233.50 808.31,421.75 808.38,422.00 870.56,611.07">
        <lane id="153_0" index="0" speed="13.89" length="396.11" shape="750.88,233.50 808.31,421.75 808.38,422.00 870.56,611.07"/>
    </edge>
    <edge id="159" from="50" to="32" priority="-1">
        <lane id="159_0" index="0" speed="13.89" length="227.63" shape="1016.11,136.47 799.92,207.70"/>
    </edge>
    <edge id="16" from="12" to="13" priority="-1">
        <lane id="16_0" index="0" speed="13.89" length="91.43" shape="333.41,227.30 423.98,239.75"/>
    </edge>
    <edge id="160" from="32" to="50" priority="-1">
        <lane id="160_0" index="0" speed="13.89" length="227.63" shape="798.91,204.66 1015.11,133.43"/>
    </edge>
    <edge id="161" from="52" to="79" priority="-1" spreadType="center" shape="983.88,831.75 1036.44,831.75 1064.69,831.07 1176.38,827.25">
        <lane id="161_0" index="0" speed="13.89" length="192.57" shape="983.88,828.55 1036.40,828.55 1064.60,827.87 1176.27,824.05"/>
        <lane id="161_1" index="1" speed="13.89" length="192.57" shape="983.88,831.75 1036.44,831.75 1064.69,831.07 1176.38,827.25"/>
        <lane id="161_2" index="2" speed="13.89" length="192.57" shape="983.88,834.95 1036.48,834.95 1064.78,834.27 1176.49,830.45"/>
    </edge>
    <edge id="165" from="165-begin" to="26" priority="-1" spreadType="center" shape="1764.19,672.44 1594.00,661.13 1587.75,658.00 1584.75,651.32 1589.25,617.00 1598.56,575.57">
        <lane id="165_0" index="0" speed="13.89" length="250.75" shape="1764.19,672.44 1594.00,661.13 1587.75,658.00 1584.75,651.32 1589.25,617.00 1596.10,586.51"/>
    </edge>
    <edge id="166" from="26" to="166-end" priority="-1" spreadType="center" shape="1602.00,576.32 1592.75,617.63 1588.75,651.13 1590.81,655.19 1596.75,657.82 1764.44,668.94">
        <lane id="166_0" index="0" speed="13.89" length="243.95" shape="1599.55,587.28 1592.75,617.63 1588.75,651.13 1590.81,655.19 1596.75,657.82 1764.44,668.94"/>
    </edge>
    <edge id="17" from="15" to="16" priority="-1" spreadType="center" shape="792.63,816.82 722.50,844.50 700.88,849.32 664.50,853.25">
        <lane id="17_0" index="0" speed="13.89" length="133.14" shape="793.22,818.31 722.97,846.03 701.14,850.90 665.67,854.73"/>
        <lane id="17_1" index="1" speed="13.89" length="133.14" shape="792.04,815.33 722.03,842.97 700.62,847.74 665.32,851.55"/>
    </edge>
    <edge id="171" from="62" to="52" priority="-1" spreadType="center" shape="966.81,642.88 966.81,654.25 975.56,823.94">
        <lane id="171_0" index="0" speed="13.89" length="173.84" shape="966.81,649.62 966.81,654.25 975.52,823.24"/>
    </edge>
    <edge id="173" from="68" to="48" priority="-1" spreadType="center" shape="1211.88,613.88 1197.06,573.69 1173.06,512.82 1144.00,436.88 1139.13,424.57 1135.94,416.57 1109.31,352.25">
        <lane id="173_0" index="0" speed="13.89" length="271.06" shape="1211.58,613.06 1197.06,573.69 1173.06,512.82 1144.00,436.88 1139.13,424.57 1135.94,416.57 1112.79,360.66"/>
    </edge>
    <edge id="179" from="81" to="57" priority="-1">
        <lane id="179_0" index="0" allow="bus" speed="13.89" length="206.53" shape="845.94,923.87 652.10,995.16"/>
    </edge>
    <edge id="18" from="17" to="15" priority="-1" spreadType="center" shape="818.25,843.82 807.81,819.82">
        <lane id="18_0" index="0" speed="13.89" length="26.17" shape="816.78,844.46 806.34,820.46"/>
        <lane id="18_1" index="1" speed="13.89" length="26.17" shape="819.72,843.18 809.28,819.18"/>
    </edge>
    <edge id="180" from="57" to="81" priority="-1">
        <lane id="180_0" index="0" speed="13.89" length="206.53" shape="650.99,992.16 844.83,920.87"/>
    </edge>
    <edge id="181" from="81" to="17" priority="-1" spreadType="center" shape="846.38,906.32 819.81,846.94">
        <lane id="181_0" index="0" speed="13.89" length="65.05" shape="844.92,906.97 818.35,847.59"/>
        <lane id="181_1" index="1" speed="13.89" length="65.05" shape="847.84,905.67 821.27,846.29"/>
    </edge>
    <edge id="185" from="70" to="68" priority="-1">
        <lane id="185_0" index="0" allow="bus" speed="13.89" length="57.81" shape="1276.70,615.14 1219.23,621.34"/>
    </edge>
    <edge id="186" from="68" to="70" priority="-1">
        <lane id="186_0" index="0" speed="13.89" length="57.81" shape="1218.88,618.16 1276.36,611.96"/>
    </edge>
    <edge id="187" from="63" to="82" priority="-1">
        <lane id="187_0" index="0" allow="bus" speed="13.89" length="84.31" shape="869.51,626.55 785.85,616.04"/>
    </edge>
    <edge id="188" from="82" to="63" priority="-1">
        <lane id="188_0" index="0" speed="13.89" length="84.31" shape="786.25,612.86 869.91,623.38"/>
    </edge>
    <edge id="189[0]" from="54" to="84" priority="-1">
        <lane id="189[0]_0" index="0" speed="13.89" length="5.07" shape="557.33,564.99 562.30,565.99"/>
    </edge>
    <edge id="189[1][0]+20000" from="84" to="85" priority="-1">
        <lane id="189[1][0]+20000_0" index="0" allow="bus" speed="13.89" length="29.15" shape="570.78,564.48 599.29,570.61"/>
        <lane id="189[1][0]+20000_1" index="1" speed="13.89" length="29.15" shape="570.11,567.61 598.61,573.74"/>
    </edge>
    <edge id="189[1][1]" from="85" to="82" priority="-1">
        <lane id="189[1][1]_0" index="0" speed="13.89" length="171.59" shape="606.44,575.41 774.29,611.02"/>
    </edge>
    <edge id="19" from="18" to="19" priority="-1">
        <lane id="19_0" index="0" speed="13.89" length="69.17" shape="460.11,378.25 391.31,371.08"/>
    </edge>
    <edge id="190" from="82" to="54" priority="-1">
        <lane id="190_0" index="0" allow="bus" speed="13.89" length="221.75" shape="773.62,614.15 556.69,568.19"/>
    </edge>
    <edge id="191" from="82" to="15" priority="-1">
        <lane id="191_0" index="0" speed="13.89" length="168.68" shape="780.59,621.30 801.49,788.67"/>
    </edge>
    <edge id="194" from="79" to="66" priority="-1" spreadType="center" shape="1186.81,814.50 1182.19,771.57 1157.69,640.82">
        <lane id="194_0" index="0" speed="13.89" length="176.20" shape="1186.81,814.50 1182.19,771.57 1157.69,640.82"/>
    </edge>
    <edge id="195" from="195-begin" to="50" priority="-1" spreadType="center" shape="985.56,0.00 987.81,12.69 994.19,38.38 997.88,50.50 1008.50,87.00 1020.69,122.75">
        <lane id="195_0" index="0" speed="13.89" length="126.94" shape="985.71,0.86 987.81,12.69 994.19,38.38 997.88,50.50 1008.50,87.00 1020.69,122.75"/>
    </edge>
    <edge id="197" from="46" to="70" priority="-1" spreadType="center" shape="1329.75,406.94 1324.50,427.82 1322.63,434.07 1317.06,458.38 1315.00,470.32 1308.06,489.00 1282.25,607.88">
        <lane id="197_0" index="0" speed="13.89" length="204.11" shape="1329.75,406.94 1324.50,427.82 1322.63,434.07 1317.06,458.38 1315.00,470.32 1308.06,489.00 1282.80,605.36"/>
    </edge>
    <edge id="1b" from="0" to="1b" priority="-1" spreadType="center" shape="1412.95,818.60 1490.47,840.90">
        <lane id="1b_0" index="0" speed="13.89" length="60.41" shape="1419.12,818.71 1477.17,835.41"/>
        <lane id="1b_1" index="1" speed="13.89" length="60.41" shape="1418.24,821.79 1476.29,838.49"/>
    </edge>
    <edge id="2" from="2" to="3" priority="-1" spreadType="center" shape="1441.13,817.25 1489.07,825.69">
        <lane id="2_0" index="0" speed="13.89" length="39.68" shape="1441.68,814.10 1480.77,820.98"/>
        <lane id="2_1" index="1" speed="13.89" length="39.68" shape="1441.13,817.25 1480.21,824.13"/>
        <lane id="2_2" index="2" speed="13.89" length="39.68" shape="1440.58,820.40 1479.66,827.28"/>
    </edge>
    <edge id="20" from="19" to="18" priority="-1">
        <lane id="20_0" index="0" speed="13.89" length="69.17" shape="391.64,367.90 460.45,375.07"/>
    </edge>
    <edge id="200" from="46" to="49" priority="-1" spreadType="center" shape="1333.63,387.63 1351.44,316.69">
        <lane id="200_0" index="0" speed="13.89" length="82.99" shape="1333.63,387.63 1353.84,307.14"/>
    </edge>
    <edge id="20001+87[1][0]" from="59" to="60" priority="-1">
        <lane id="20001+87[1][0]_0" index="0" allow="bus" speed="13.89" length="29.44" shape="890.82,623.49 919.83,628.53"/>
        <lane id="20001+87[1][0]_1" index="1" speed="13.89" length="29.44" shape="890.27,626.64 919.28,631.68"/>
    </edge>
    <edge id="20002+89[1][0]" from="64" to="65" priority="-1">
        <lane id="20002+89[1][0]_0" index="0" allow="bus" speed="13.89" length="23.62" shape="1093.90,626.33 1117.44,624.42"/>
        <lane id="20002+89[1][0]_1" index="1" speed="13.89" length="23.62" shape="1094.16,629.52 1117.70,627.61"/>
    </edge>
    <edge id="201" from="27" to="1c" priority="-1" spreadType="center" shape="1564.06,595.69 1525.19,741.63 1508.38,808.94 1504.51,825.41">
        <lane id="201_0" index="0" speed="13.89" length="231.37" shape="1567.15,596.51 1528.29,742.43 1511.49,809.69 1508.99,820.34"/>
        <lane id="201_1" index="1" speed="13.89" length="231.37" shape="1564.06,595.69 1525.19,741.63 1508.38,808.94 1505.87,819.61"/>
        <lane id="201_2" index="2" speed="13.89" length="231.37" shape="1560.97,594.87 1522.09,740.83 1505.27,808.19 1502.76,818.88"/>
    </edge>
    <edge id="201c" from="1c" to="1" priority="-1" spreadType="center">
        <lane id="201c_0" index="0" speed="13.89" length="8.16" shape="1505.85,832.99 1503.80,840.88"/>
        <lane id="201c_1" index="1" speed="13.89" length="8.16" shape="1502.75,832.18 1500.71,840.08"/>
        <lane id="201c_2" index="2" speed="13.89" length="8.16" shape="1499.66,831.38 1497.61,839.28"/>
    </edge>
    <edge id="202" from="3" to="29" priority="-1" spreadType="center" shape="1489.07,825.69 1491.50,815.07 1497.94,790.82 1511.19,738.32 1529.63,663.50">
        <lane id="202_0" index="0" speed="13.89" length="166.82" shape="1487.82,816.82 1488.39,814.30 1494.84,790.02 1508.09,737.55 1528.44,654.97"/>
        <lane id="202_1" index="1" speed="13.89" length="166.82" shape="1490.94,817.54 1491.50,815.07 1497.94,790.82 1511.19,738.32 1531.54,655.73"/>
        <lane id="202_2" index="2" speed="13.89" length="166.82" shape="1494.06,818.25 1494.61,815.84 1501.04,791.62 1514.29,739.09 1534.65,656.50"/>
    </edge>
    <edge id="203[0]" from="203-begin" to="78" priority="1" spreadType="center">
        <lane id="203[0]_0" index="0" speed="13.89" length="401.19" shape="1765.76,1337.84 1442.89,1099.70"/>
        <lane id="203[0]_1" index="1" speed="13.89" length="401.19" shape="1767.66,1335.26 1444.79,1097.12"/>
        <lane id="203[0]_2" index="2" speed="13.89" length="401.19" shape="1769.56,1332.68 1446.69,1094.55"/>
    </edge>
    <edge id="203[1]" from="78" to="1b" priority="1" spreadType="center" shape="1425.56,1100.82 1427.31,1094.57 1427.19,1067.75 1474.06,887.69 1483.31,846.88">
        <lane id="203[1]_0" index="0" speed="13.89" length="229.75" shape="1424.01,1071.22 1423.99,1067.35 1470.95,886.93 1479.70,848.32"/>
        <lane id="203[1]_1" index="1" speed="13.89" length="229.75" shape="1427.21,1071.80 1427.19,1067.75 1474.06,887.69 1482.82,849.03"/>
        <lane id="203[1]_2" index="2" speed="13.89" length="229.75" shape="1430.41,1072.38 1430.39,1068.15 1477.17,888.45 1485.94,849.73"/>
    </edge>
    <edge id="203[1]b" from="1b" to="3" priority="-1" spreadType="center">
        <lane id="203[1]b_0" index="0" speed="13.89" length="0.20" shape="1483.96,832.68 1484.01,832.49"/>
        <lane id="203[1]b_1" index="1" speed="13.89" length="0.20" shape="1487.06,833.48 1487.11,833.29"/>
        <lane id="203[1]b_2" index="2" speed="13.89" length="0.20" shape="1490.16,834.28 1490.21,834.09"/>
    </edge>
    <edge id="204[1][0]" from="43" to="44" priority="-1" spreadType="center">
        <lane id="204[1][0]_0" index="0" speed="13.89" length="0.54" shape="1469.80,1065.42 1469.97,1065.94"/>
        <lane id="204[1][0]_1" index="1" speed="13.89" length="0.54" shape="1466.76,1066.41 1466.92,1066.92"/>
    </edge>
    <edge id="204[1][1]" from="44" to="204-end" priority="-1" spreadType="center" shape="1469.13,1079.18 1469.42,1088.94 1474.63,1099.17 1817.58,1347.94">
        <lane id="204[1][1]_0" index="0" speed="13.89" length="436.51" shape="1472.58,1087.49 1472.60,1088.13 1477.13,1097.03 1819.46,1345.35"/>
        <lane id="204[1][1]_1" index="1" speed="13.89" length="436.51" shape="1469.38,1087.58 1469.42,1088.94 1474.63,1099.17 1817.58,1347.94"/>
        <lane id="204[1][1]_2" index="2" speed="13.89" length="436.51" shape="1466.18,1087.68 1466.24,1089.75 1472.13,1101.31 1815.70,1350.53"/>
    </edge>
    <edge id="204a[0]" from="1" to="204c" priority="-1" spreadType="center" shape="1499.13,847.69 1489.81,887.69 1456.69,1026.13 1455.94,1029.13 1455.19,1035.82 1457.38,1044.50">
        <lane id="204a[0]_0" index="0" speed="13.89" length="190.30" shape="1501.02,853.66 1492.92,888.43 1459.80,1026.88 1459.10,1029.70 1458.43,1035.60 1458.89,1037.40"/>
        <lane id="204a[0]_1" index="1" speed="13.89" length="190.30" shape="1497.91,852.93 1489.81,887.69 1456.69,1026.13 1455.94,1029.13 1455.19,1035.82 1455.79,1038.18"/>
        <lane id="204a[0]_2" index="2" speed="13.89" length="190.30" shape="1494.79,852.21 1486.70,886.95 1453.58,1025.38 1452.78,1028.56 1451.95,1036.04 1452.68,1038.97"/>
    </edge>
    <edge id="204b[0]" from="204c" to="43" priority="-1" spreadType="center">
        <lane id="204b[0]_0" index="0" speed="13.89" length="0.20" shape="1465.39,1051.30 1465.49,1051.48"/>
        <lane id="204b[0]_1" index="1" speed="13.89" length="0.20" shape="1462.60,1052.86 1462.70,1053.04"/>
        <lane id="204b[0]_2" index="2" speed="13.89" length="0.20" shape="1459.80,1054.42 1459.90,1054.59"/>
    </edge>
    <edge id="206" from="35" to="25" priority="-1" spreadType="center">
        <lane id="206_0" index="0" speed="13.89" length="95.43" shape="546.41,115.45 639.05,92.55"/>
    </edge>
    <edge id="209" from="34" to="209-end" priority="-1" spreadType="center" shape="1579.44,464.44 1675.38,80.38">
        <lane id="209_0" index="0" speed="13.89" length="396.59" shape="1576.34,463.66 1672.45,78.90"/>
        <lane id="209_1" index="1" speed="13.89" length="396.59" shape="1579.44,464.44 1675.56,79.67"/>
        <lane id="209_2" index="2" speed="13.89" length="396.59" shape="1582.54,465.22 1678.66,80.45"/>
    </edge>
    <edge id="210" from="210-begin" to="33" priority="-1" spreadType="center" shape="1691.94,85.07 1683.06,126.82 1679.75,143.25 1675.56,160.19 1669.75,190.82 1638.13,296.82 1602.13,437.94">
        <lane id="210_0" index="0" speed="13.89" length="364.33" shape="1695.07,85.74 1686.19,127.47 1682.87,143.95 1678.69,160.87 1672.86,191.58 1641.21,297.67 1605.23,438.73"/>
        <lane id="210_1" index="1" speed="13.89" length="364.33" shape="1691.94,85.07 1683.06,126.82 1679.75,143.25 1675.56,160.19 1669.75,190.82 1638.13,296.82 1602.13,437.94"/>
        <lane id="210_2" index="2" speed="13.89" length="364.33" shape="1688.81,84.40 1679.93,126.17 1676.63,142.55 1672.43,159.51 1666.64,190.06 1635.05,295.97 1599.03,437.15"/>
    </edge>
    <edge id="211" from="7" to="36" priority="-1" spreadType="center" shape="391.86,114.43 514.38,73.75">
        <lane id="211_0" index="0" speed="13.89" length="133.68" shape="397.12,112.68 523.99,70.56"/>
    </edge>
    <edge id="212" from="212-begin" to="7" priority="-1" spreadType="center" shape="524.94,74.13 392.86,117.47">
        <lane id="212_0" index="0" speed="13.89" length="133.46" shape="524.94,74.13 398.13,115.74"/>
    </edge>
    <edge id="218" from="86" to="30" priority="-1" spreadType="center">
        <lane id="218_0" index="0" speed="13.89" length="112.48" shape="564.37,379.81 570.14,267.47"/>
    </edge>
    <edge id="219" from="18" to="86" priority="-1">
        <lane id="219_0" index="0" speed="13.89" length="87.23" shape="471.64,376.21 558.43,384.91"/>
    </edge>
    <edge id="21a" from="20c" to="21m" priority="-1" spreadType="center" shape="447.06,516.94 434.50,496.50">
        <lane id="21a_0" index="0" speed="13.89" length="19.34" shape="447.06,516.94 436.94,500.47"/>
    </edge>
    <edge id="21b" from="21m" to="19" priority="-1" spreadType="center" shape="434.50,496.50 430.13,486.19 383.31,382.32">
        <lane id="21b_0" index="0" speed="13.89" length="125.49" shape="433.24,493.52 430.13,486.19 381.83,379.04"/>
    </edge>
    <edge id="22" from="19" to="21" priority="-1" spreadType="center">
        <lane id="22_0" index="0" speed="13.89" length="76.90" shape="387.35,376.56 418.88,446.71"/>
    </edge>
    <edge id="220" from="86" to="18" priority="-1">
        <lane id="220_0" index="0" speed="13.89" length="87.23" shape="558.11,388.10 471.32,379.40"/>
    </edge>
    <edge id="220b" from="220-begin" to="86" priority="-1" spreadType="center" shape="617.00,413.94 600.69,406.07 579.81,394.19 563.80,388.39">
        <lane id="220b_0" index="0" speed="13.89" length="53.83" shape="617.00,413.94 600.69,406.07 579.81,394.19 568.81,390.20"/>
    </edge>
    <edge id="222" from="87" to="222-end" priority="-1" spreadType="center" shape="983.31,860.44 979.38,840.57">
        <lane id="222_0" index="0" speed="13.89" length="34.72" shape="986.12,874.63 979.38,840.57"/>
    </edge>
    <edge id="224[0]" from="224-begin" to="87" priority="-1" spreadType="center">
        <lane id="224[0]_0" index="0" speed="13.89" length="324.70" shape="1061.81,1193.50 985.90,877.80"/>
    </edge>
    <edge id="224[1]" from="87" to="81" priority="-1" spreadType="center" shape="985.56,876.38 985.44,875.94 984.69,873.25 981.69,870.63 978.56,869.75 973.44,870.63 857.69,917.44">
        <lane id="224[1]_0" index="0" speed="13.89" length="137.64" shape="985.15,874.90 984.69,873.25 981.69,870.63 978.56,869.75 973.44,870.63 858.95,916.93"/>
    </edge>
    <edge id="24" from="12" to="19" priority="-1">
        <lane id="24_0" index="0" speed="13.89" length="137.89" shape="328.89,235.82 382.97,362.65"/>
    </edge>
    <edge id="26" from="23" to="25-begin" priority="-1" shape="512.69,716.19 488.81,710.63 450.44,705.07 179.81,668.63">
        <lane id="26_0" index="0" speed="13.89" length="336.25" shape="512.33,717.75 488.51,712.20 450.22,706.65 179.55,670.21"/>
    </edge>
    <edge id="28" from="24" to="28-end" priority="-1" spreadType="center" shape="686.56,47.94 679.19,28.32 640.31,38.57">
        <lane id="28_0" index="0" speed="13.89" length="60.54" shape="686.34,47.35 679.19,28.32 640.31,38.57"/>
    </edge>
    <edge id="3" from="0" to="2" priority="-1" spreadType="center" shape="1408.73,816.13 1415.63,812.50 1433.31,815.88">
        <lane id="3_0" index="0" speed="13.89" length="15.58" shape="1417.21,811.17 1433.61,814.31"/>
        <lane id="3_1" index="1" speed="13.89" length="15.58" shape="1418.81,814.74 1433.01,817.45"/>
    </edge>
    <edge id="30" from="25" to="30-end" priority="-1" spreadType="center">
        <lane id="30_0" index="0" speed="13.89" length="38.53" shape="642.94,85.75 631.94,48.82"/>
    </edge>
    <edge id="31" from="26" to="27" priority="-1" shape="1602.33,570.96 1585.13,574.63">
        <lane id="31_0" index="0" speed="13.89" length="11.38" shape="1591.17,581.52 1580.01,583.90"/>
        <lane id="31_1" index="1" allow="bus" speed="13.89" length="11.38" shape="1590.51,578.39 1579.38,580.76"/>
        <lane id="31_2" index="2" speed="13.89" length="11.38" shape="1589.84,575.26 1578.75,577.63"/>
    </edge>
    <edge id="32" from="25" to="28" priority="-1" spreadType="center">
        <lane id="32_0" index="0" speed="13.89" length="144.73" shape="646.41,96.31 695.54,232.45"/>
    </edge>
    <edge id="33" from="13" to="7" priority="-1" spreadType="center">
        <lane id="33_0" index="0" speed="13.89" length="116.65" shape="428.53,234.42 394.49,122.85"/>
    </edge>
    <edge id="34" from="29" to="27" priority="-1" spreadType="center" shape="1533.56,647.69 1551.00,580.25">
        <lane id="34_0" index="0" speed="13.89" length="58.10" shape="1530.46,646.89 1545.01,590.62"/>
        <lane id="34_1" index="1" speed="13.89" length="58.10" shape="1533.56,647.69 1548.11,591.44"/>
        <lane id="34_2" index="2" speed="13.89" length="58.10" shape="1536.66,648.49 1551.20,592.26"/>
    </edge>
    <edge id="35" from="28" to="30" priority="-1" shape="698.00,239.25 686.06,242.69 644.81,256.32 629.00,258.25 590.63,259.63 575.38,259.57">
        <lane id="35_0" index="0" speed="13.89" length="119.24" shape="692.93,242.38 686.53,244.22 645.16,257.89 629.13,259.85 590.66,261.23 576.30,261.17"/>
    </edge>
    <edge id="36" from="30" to="28" priority="-1" shape="575.38,259.57 590.63,259.63 629.00,258.25 644.81,256.32 686.06,242.69 698.00,239.25">
        <lane id="36_0" index="0" speed="13.89" length="118.32" shape="576.31,257.97 590.60,258.03 628.87,256.65 644.46,254.75 685.59,241.16 692.05,239.30"/>
    </edge>
    <edge id="37" from="13" to="30" priority="-1">
        <lane id="37_0" index="0" speed="13.89" length="128.27" shape="438.11,241.64 565.30,258.27"/>
    </edge>
    <edge id="38" from="30" to="13" priority="-1">
        <lane id="38_0" index="0" speed="13.89" length="128.27" shape="564.88,261.44 437.69,244.82"/>
    </edge>
    <edge id="39" from="31" to="28" priority="-1">
        <lane id="39_0" index="0" speed="13.89" length="40.97" shape="742.49,225.89 703.68,239.02"/>
    </edge>
    <edge id="4" from="3" to="1c" priority="-1" spreadType="center">
        <lane id="4_0" index="0" speed="13.89" length="0.20" shape="1496.55,825.55 1496.75,825.55"/>
    </edge>
    <edge id="40" from="28" to="31" priority="-1">
        <lane id="40_0" index="0" speed="13.89" length="40.97" shape="702.66,235.99 741.46,222.86"/>
    </edge>
    <edge id="41" from="31" to="32" priority="-1">
        <lane id="41_0" index="0" speed="13.89" length="37.24" shape="752.37,219.31 787.92,208.20"/>
    </edge>
    <edge id="42" from="32" to="31" priority="-1">
        <lane id="42_0" index="0" speed="13.89" length="37.24" shape="788.87,211.25 753.33,222.37"/>
    </edge>
    <edge id="43[0]" from="33" to="34" priority="-1" spreadType="center" shape="1599.37,447.79 1597.18,456.39">
        <lane id="43[0]_0" index="0" speed="13.89" length="20.98" shape="1602.47,448.58 1597.30,468.90"/>
        <lane id="43[0]_1" index="1" speed="13.89" length="20.98" shape="1599.37,447.79 1594.19,468.13"/>
        <lane id="43[0]_2" index="2" speed="13.89" length="20.98" shape="1596.27,447.00 1591.09,467.35"/>
    </edge>
    <edge id="43[1]" from="34" to="27" priority="-1" shape="1585.10,484.84 1567.23,559.94">
        <lane id="43[1]_0" index="0" speed="13.89" length="80.52" shape="1592.88,486.69 1574.24,565.05"/>
        <lane id="43[1]_1" index="1" speed="13.89" length="80.52" shape="1589.77,485.95 1571.13,564.28"/>
        <lane id="43[1]_2" index="2" speed="13.89" length="80.52" shape="1586.66,485.21 1568.02,563.51"/>
    </edge>
    <edge id="44" from="35" to="30" priority="-1" spreadType="center" shape="541.31,117.25 551.81,148.69 566.31,195.50 569.06,207.75 570.88,256.38">
        <lane id="44_0" index="0" speed="13.89" length="134.68" shape="542.86,121.89 551.81,148.69 566.31,195.50 569.06,207.75 570.74,252.58"/>
    </edge>
    <edge id="45" from="36" to="35" priority="-1" spreadType="center" shape="529.13,80.88 541.31,117.25">
        <lane id="45_0" index="0" speed="13.89" length="32.66" shape="529.13,80.88 539.50,111.85"/>
    </edge>
    <edge id="46" from="37" to="27" priority="-1">
        <lane id="46_0" index="0" speed="13.89" length="66.81" shape="1475.21,576.96 1541.13,566.21"/>
        <lane id="46_1" index="1" speed="13.89" length="66.81" shape="1475.72,580.12 1541.66,569.36"/>
        <lane id="46_2" index="2" speed="13.89" length="66.81" shape="1476.24,583.28 1542.19,572.52"/>
    </edge>
    <edge id="48" from="24" to="32" priority="-1" spreadType="center" shape="700.81,59.00 758.88,92.25 778.75,156.69 790.00,194.50">
        <lane id="48_0" index="0" speed="13.89" length="173.80" shape="700.81,59.00 758.88,92.25 778.75,156.69 790.00,194.50"/>
    </edge>
    <edge id="49" from="12" to="49-end" priority="-1" spreadType="center" shape="310.13,230.57 157.75,231.25">
        <lane id="49_0" index="0" speed="13.89" length="152.38" shape="310.13,230.57 157.75,231.25"/>
    </edge>
    <edge id="4c" from="1c" to="4-end" priority="-1" spreadType="center" shape="1504.51,825.41 1517.31,827.44 1528.19,830.19 1535.69,837.32 1536.06,845.82 1534.69,855.69 1536.06,862.13 1640.81,890.75">
        <lane id="4c_0" index="0" speed="13.89" length="159.25" shape="1513.33,826.81 1517.31,827.44 1528.19,830.19 1535.69,837.32 1536.06,845.82 1534.69,855.69 1536.06,862.13 1640.81,890.75"/>
    </edge>
    <edge id="50" from="13" to="18" priority="-1" spreadType="center">
        <lane id="50_0" index="0" speed="13.89" length="124.50" shape="432.97,250.16 464.23,370.67"/>
    </edge>
    <edge id="51" from="38" to="18" priority="-1" spreadType="center" shape="515.75,457.19 508.81,448.88 495.56,434.25 478.75,409.13 469.94,388.44">
        <lane id="51_0" index="0" speed="13.89" length="83.28" shape="515.75,457.19 508.81,448.88 495.56,434.25 478.75,409.13 469.94,388.44"/>
    </edge>
    <edge id="53[0]" from="39" to="40" priority="-1" spreadType="center" shape="468.31,527.13 473.94,531.88 476.69,539.09">
        <lane id="53[0]_0" index="0" speed="13.89" length="6.52" shape="471.20,527.47 475.29,530.92 476.00,532.79"/>
        <lane id="53[0]_1" index="1" speed="13.89" length="6.52" shape="469.13,529.92 472.59,532.84 473.01,533.93"/>
    </edge>
    <edge id="53[1][0]" from="40" to="41" priority="-1" spreadType="center">
        <lane id="53[1][0]_0" index="0" speed="13.89" length="5.24" shape="473.86,553.56 470.65,557.71"/>
        <lane id="53[1][0]_1" index="1" speed="13.89" length="5.24" shape="471.33,551.60 468.12,555.75"/>
    </edge>
    <edge id="53[1][1][0]" from="41" to="42" priority="-1" spreadType="center">
        <lane id="53[1][1][0]_0" index="0" speed="13.89" length="0.20" shape="466.27,560.77 466.12,560.90"/>
        <lane id="53[1][1][0]_1" index="1" speed="13.89" length="0.20" shape="464.15,558.37 464.00,558.50"/>
    </edge>
    <edge id="53cd" from="39a" to="39" priority="-1" spreadType="center">
        <lane id="53cd_0" index="0" speed="13.89" length="2.26" shape="459.64,521.94 461.77,522.72"/>
        <lane id="53cd_1" index="1" speed="13.89" length="2.26" shape="458.55,524.95 460.67,525.73"/>
    </edge>
    <edge id="54" from="43" to="54-end" priority="-1" spreadType="center" shape="1470.68,1057.79 1750.25,936.57">
        <lane id="54_0" index="0" speed="13.89" length="301.28" shape="1473.20,1054.95 1749.61,935.10"/>
        <lane id="54_1" index="1" speed="13.89" length="301.28" shape="1474.48,1057.89 1750.89,938.04"/>
    </edge>
    <edge id="55" from="55-begin" to="55m" priority="-1" spreadType="center">
        <lane id="55_0" index="0" allow="bus" speed="13.89" length="279.35" shape="1754.13,942.19 1500.48,1059.24"/>
    </edge>
    <edge id="55b" from="55m" to="44" priority="-1" spreadType="center">
        <lane id="55b_0" index="0" allow="bus" speed="13.89" length="18.58" shape="1494.75,1065.54 1478.14,1073.88"/>
        <lane id="55b_1" index="1" allow="bus" speed="13.89" length="18.58" shape="1493.32,1062.68 1476.71,1071.02"/>
        <lane id="55b_2" index="2" allow="bus" speed="13.89" length="18.58" shape="1491.88,1059.82 1475.27,1068.16"/>
    </edge>
    <edge id="56a" from="45" to="56m" priority="-1" spreadType="center">
        <lane id="56a_0" index="0" speed="13.89" length="18.04" shape="397.28,510.80 414.31,516.75"/>
        <lane id="56a_1" index="1" speed="13.89" length="18.04" shape="396.22,513.82 413.26,519.77"/>
    </edge>
    <edge id="56b" from="56m" to="20b" priority="1" spreadType="center">
        <lane id="56b_0" index="0" speed="13.89" length="16.12" shape="422.89,519.89 437.97,525.58"/>
        <lane id="56b_1" index="1" speed="13.89" length="16.12" shape="421.76,522.89 436.84,528.58"/>
    </edge>
    <edge id="57[0]" from="46" to="47" priority="-1">
        <lane id="57[0]_0" index="0" speed="13.89" length="182.55" shape="1324.86,398.33 1151.02,342.63"/>
    </edge>
    <edge id="57[1]" from="47" to="48" priority="-1" shape="1148.63,340.19 1144.81,339.38 1131.63,344.25 1117.13,350.88">
        <lane id="57[1]_0" index="0" speed="13.89" length="29.69" shape="1148.30,341.76 1144.93,341.04 1132.24,345.73 1120.68,351.02"/>
    </edge>
    <edge id="58[0]" from="48" to="47" priority="-1" shape="1113.31,331.63 1127.63,326.19 1138.50,323.07 1147.13,322.75 1152.31,325.88 1148.63,340.19">
        <lane id="58[0]_0" index="0" speed="13.89" length="59.95" shape="1112.74,330.13 1127.12,324.67 1138.25,321.48 1147.55,321.13 1154.16,325.13 1150.18,340.59"/>
    </edge>
    <edge id="58[1]" from="47" to="46" priority="-1">
        <lane id="58[1]_0" index="0" speed="13.89" length="182.55" shape="1151.99,339.59 1325.84,395.29"/>
    </edge>
    <edge id="59" from="21" to="39a" priority="-1" spreadType="center">
        <lane id="59_0" index="0" speed="13.89" length="71.43" shape="423.70,453.15 455.52,517.10"/>
        <lane id="59_1" index="1" speed="13.89" length="71.43" shape="420.83,454.58 452.65,518.53"/>
    </edge>
    <edge id="60" from="49" to="60-end" priority="-1" spreadType="center" shape="1355.88,297.19 1372.38,232.19 1377.63,211.82 1383.63,185.38 1389.63,164.75 1394.06,122.38 1397.75,92.00">
        <lane id="60_0" index="0" speed="13.89" length="209.90" shape="1355.88,297.19 1372.38,232.19 1377.63,211.82 1383.63,185.38 1389.63,164.75 1394.06,122.38 1397.75,92.00"/>
    </edge>
    <edge id="61" from="50" to="48" priority="-1">
        <lane id="61_0" index="0" speed="13.89" length="199.87" shape="1027.70,142.74 1101.11,328.64"/>
    </edge>
    <edge id="62" from="48" to="50" priority="-1">
        <lane id="62_0" index="0" speed="13.89" length="199.87" shape="1098.13,329.82 1024.72,143.91"/>
    </edge>
    <edge id="65" from="51" to="46" priority="-1">
        <lane id="65_0" index="0" speed="13.89" length="98.88" shape="1431.21,431.57 1336.83,402.10"/>
    </edge>
    <edge id="66" from="46" to="51" priority="-1">
        <lane id="66_0" index="0" speed="13.89" length="98.88" shape="1337.78,399.04 1432.16,428.52"/>
    </edge>
    <edge id="67" from="9" to="23" priority="-1" spreadType="center" shape="573.50,838.50 556.44,797.25 531.63,735.44">
        <lane id="67_0" index="0" speed="13.89" length="111.33" shape="572.02,839.11 554.96,797.85 530.12,735.96"/>
        <lane id="67_1" index="1" speed="13.89" length="111.33" shape="574.98,837.89 557.92,796.65 533.08,734.75"/>
    </edge>
    <edge id="68" from="23" to="8" priority="-1" spreadType="center" shape="537.81,732.82 554.56,773.82 564.88,800.00">
        <lane id="68_0" index="0" speed="13.89" length="69.38" shape="539.29,732.21 556.04,773.22 565.25,796.58"/>
        <lane id="68_1" index="1" speed="13.89" length="69.38" shape="536.33,733.43 553.08,774.42 562.27,797.75"/>
    </edge>
    <edge id="69" from="15" to="52" priority="-1" spreadType="center" shape="787.00,804.94 824.70,801.24 839.19,805.07 897.81,824.50 943.75,831.75 964.88,831.75">
        <lane id="69_0" index="0" speed="13.89" length="136.00" shape="832.93,801.76 839.65,803.54 898.19,822.94 943.88,830.15 964.88,830.15"/>
        <lane id="69_1" index="1" speed="13.89" length="136.00" shape="832.67,805.00 838.73,806.60 897.43,826.06 943.62,833.35 964.88,833.35"/>
    </edge>
    <edge id="71" from="16" to="9" priority="-1" spreadType="center" shape="658.81,855.75 627.25,857.94 608.88,858.94">
        <lane id="71_0" index="0" speed="13.89" length="61.20" shape="658.00,859.01 627.45,861.13 596.88,862.80"/>
        <lane id="71_1" index="1" speed="13.89" length="61.20" shape="657.77,855.82 627.25,857.94 596.70,859.60"/>
        <lane id="71_2" index="2" speed="13.89" length="61.20" shape="657.55,852.63 627.05,854.75 596.51,856.41"/>
    </edge>
    <edge id="72[0]" from="9" to="53" priority="-1" spreadType="center" shape="593.19,849.13 648.44,845.94 696.50,840.07 718.06,835.82 768.63,816.34">
        <lane id="72[0]_0" index="0" speed="13.89" length="170.33" shape="595.90,845.77 648.15,842.75 696.00,836.91 717.17,832.73 761.23,815.76"/>
        <lane id="72[0]_1" index="1" speed="13.89" length="170.33" shape="596.08,848.96 648.44,845.94 696.50,840.07 718.06,835.82 762.38,818.75"/>
        <lane id="72[0]_2" index="2" speed="13.89" length="170.33" shape="596.27,852.16 648.73,849.13 697.00,843.23 718.95,838.91 763.53,821.74"/>
    </edge>
    <edge id="72[1]" from="53" to="15" priority="1" spreadType="center" shape="768.63,816.34 787.00,808.94">
        <lane id="72[1]_0" index="0" speed="13.89" length="19.40" shape="770.59,813.83 788.59,806.58"/>
        <lane id="72[1]_1" index="1" speed="13.89" length="19.40" shape="771.78,816.80 789.76,809.55"/>
    </edge>
    <edge id="74" from="23" to="53" priority="-1" spreadType="center" shape="537.25,719.50 566.81,726.38 639.25,743.07 701.63,761.57 747.25,774.75 755.94,782.13 758.94,793.88 758.56,804.07 760.25,808.69 768.63,816.34">
        <lane id="74_0" index="0" speed="13.89" length="256.95" shape="538.81,719.86 566.81,726.38 639.25,743.07 701.63,761.57 747.25,774.75 755.94,782.13 758.94,793.88 758.56,804.07 760.25,808.69 762.22,810.49"/>
    </edge>
    <edge id="75" from="54" to="38" priority="-1" spreadType="center" shape="552.06,565.57 552.38,549.82 552.69,537.50 553.69,527.44 553.38,516.44 548.50,497.69 542.00,486.69 535.88,477.25 529.06,469.82">
        <lane id="75_0" index="0" speed="13.89" length="94.80" shape="552.22,557.69 552.38,549.82 552.69,537.50 553.69,527.44 553.38,516.44 548.50,497.69 542.00,486.69 535.88,477.25 529.06,469.82"/>
    </edge>
    <edge id="77[0]" from="54" to="40" priority="-1" shape="552.06,565.57 516.56,557.75 508.13,555.00 489.38,549.94 480.88,549.82">
        <lane id="77[0]_0" index="0" allow="bus" speed="13.89" length="66.48" shape="545.53,565.77 516.14,559.30 507.67,556.53 489.16,551.54 480.86,551.42"/>
    </edge>
    <edge id="77[1][0]" from="42" to="20a" priority="-1" spreadType="center" shape="458.88,560.88 450.88,559.32 445.88,556.82 440.69,552.88 438.00,548.00 437.54,537.82">
        <lane id="77[1][0]_0" index="0" speed="13.89" length="29.56" shape="455.62,561.88 450.36,560.85 445.03,558.18 439.45,553.95 436.42,548.45 436.10,541.34"/>
        <lane id="77[1][0]_1" index="1" speed="13.89" length="29.56" shape="456.24,558.73 451.40,557.79 446.73,555.46 441.93,551.81 439.58,547.55 439.29,541.20"/>
    </edge>
    <edge id="77[1][1]" from="20a" to="77-end" priority="-1" spreadType="center" shape="437.54,537.82 391.31,517.63 317.88,488.69 0.00,364.94">
        <lane id="77[1][1]_0" index="0" speed="13.89" length="464.98" shape="432.49,535.61 391.31,517.63 317.88,488.69 -0.00,364.94"/>
    </edge>
    <edge id="77ab" from="20a" to="20b" priority="2" spreadType="center">
        <lane id="77ab_0" index="0" speed="13.89" length="0.74" shape="438.06,533.83 438.45,533.19"/>
        <lane id="77ab_1" index="1" speed="13.89" length="0.74" shape="440.81,535.47 441.19,534.84"/>
    </edge>
    <edge id="77bc" from="20b" to="20c" priority="-1" spreadType="center">
        <lane id="77bc_0" index="0" speed="13.89" length="0.93" shape="444.91,526.00 445.72,525.54"/>
        <lane id="77bc_1" index="1" speed="13.89" length="0.93" shape="446.52,528.77 447.33,528.31"/>
    </edge>
    <edge id="77cd" from="20c" to="39a" priority="-1" spreadType="center">
        <lane id="77cd_0" index="0" speed="13.89" length="0.20" shape="453.22,521.90 453.41,521.83"/>
        <lane id="77cd_1" index="1" speed="13.89" length="0.20" shape="454.31,524.91 454.49,524.85"/>
    </edge>
    <edge id="78[0]" from="78-begin" to="45" priority="-1" spreadType="center">
        <lane id="78[0]_0" index="0" speed="13.89" length="413.70" shape="3.31,360.69 389.29,509.57"/>
    </edge>
    <edge id="78[1][1]" from="40" to="54" priority="-1" shape="480.88,539.00 493.13,545.13 552.06,565.57">
        <lane id="78[1][1]_0" index="0" speed="13.89" length="69.32" shape="481.60,537.57 493.75,543.65 546.40,561.91"/>
    </edge>
    <edge id="79" from="41" to="23" priority="-1" spreadType="center" shape="469.44,562.63 469.56,570.63 471.06,575.75 496.06,637.75 524.94,705.07">
        <lane id="79_0" index="0" speed="13.89" length="150.90" shape="469.45,563.01 469.56,570.63 471.06,575.75 496.06,637.75 524.09,703.08"/>
    </edge>
    <edge id="8" from="5" to="6" priority="-1" spreadType="center" shape="251.44,68.44 255.56,71.50 277.00,122.19">
        <lane id="8_0" index="0" speed="13.89" length="74.61" shape="239.85,59.83 255.56,71.50 277.00,122.19"/>
    </edge>
    <edge id="80" from="23" to="56" priority="-1" spreadType="center" shape="519.38,705.07 491.00,637.82 469.19,585.25">
        <lane id="80_0" index="0" speed="13.89" length="125.15" shape="519.38,705.07 491.00,637.82 471.01,589.64"/>
    </edge>
    <edge id="82" from="39" to="38" priority="-1" spreadType="center" shape="470.81,517.88 512.13,471.32">
        <lane id="82_0" index="0" speed="13.89" length="62.25" shape="470.81,517.88 512.13,471.32"/>
    </edge>
    <edge id="83" from="57" to="10" priority="-1" spreadType="center" shape="636.75,990.07 610.57,929.48">
        <lane id="83_0" index="0" speed="13.89" length="62.01" shape="636.75,990.07 612.15,933.15"/>
    </edge>
    <edge id="84" from="9" to="57" priority="-1" spreadType="center" shape="592.75,868.19 643.75,989.19">
        <lane id="84_0" index="0" speed="13.89" length="128.55" shape="593.06,868.92 642.99,987.38"/>
    </edge>
    <edge id="85" from="85-begin" to="9" priority="-1" spreadType="center" shape="241.13,906.38 454.69,861.19 515.88,852.44 557.88,850.32 560.00,850.19">
        <lane id="85_0" index="0" speed="13.89" length="333.15" shape="240.47,903.25 454.13,858.04 515.57,849.25 557.72,847.12 568.67,846.45"/>
        <lane id="85_1" index="1" speed="13.89" length="333.15" shape="241.13,906.38 454.69,861.19 515.88,852.44 557.88,850.32 568.85,849.65"/>
        <lane id="85_2" index="2" speed="13.89" length="333.15" shape="241.79,909.51 455.25,864.34 516.19,855.63 558.04,853.52 569.04,852.84"/>
    </edge>
    <edge id="86" from="9" to="86-end" priority="-1" spreadType="center" shape="578.31,861.88 509.44,865.94 467.31,870.88 253.25,919.44">
        <lane id="86_0" index="0" speed="13.89" length="322.19" shape="569.79,865.59 509.72,869.13 467.85,874.04 253.96,922.56"/>
        <lane id="86_1" index="1" speed="13.89" length="322.19" shape="569.61,862.39 509.44,865.94 467.31,870.88 253.25,919.44"/>
        <lane id="86_2" index="2" speed="13.89" length="322.19" shape="569.42,859.20 509.16,862.75 466.77,867.72 252.54,916.32"/>
    </edge>
    <edge id="87[0]" from="63" to="59" priority="-1">
        <lane id="87[0]_0" index="0" speed="13.89" length="4.30" shape="878.15,624.57 882.39,625.29"/>
    </edge>
    <edge id="87[1][1]" from="60" to="61" priority="-1">
        <lane id="87[1][1]_0" index="0" speed="13.89" length="1.12" shape="927.15,633.08 928.25,633.28"/>
    </edge>
    <edge id="88" from="61" to="63" priority="-1">
        <lane id="88_0" index="0" allow="bus" speed="13.89" length="50.84" shape="927.69,636.48 877.61,627.74"/>
    </edge>
    <edge id="89[0]" from="62" to="64" priority="-1">
        <lane id="89[0]_0" index="0" speed="13.89" length="115.07" shape="971.62,640.83 1086.20,630.21"/>
    </edge>
    <edge id="89[1][1]" from="65" to="66" priority="-1">
        <lane id="89[1][1]_0" index="0" speed="13.89" length="24.34" shape="1125.67,626.98 1149.94,625.12"/>
    </edge>
    <edge id="9" from="6" to="7" priority="-1" shape="288.25,134.69 308.06,137.57 326.69,136.88 381.44,119.44 392.38,115.94">
        <lane id="9_0" index="0" speed="13.89" length="93.17" shape="296.47,134.27 308.15,135.97 326.41,135.29 380.95,117.92 386.52,116.14"/>
    </edge>
    <edge id="90" from="66" to="62" priority="-1">
        <lane id="90_0" index="0" allow="bus" speed="13.89" length="179.00" shape="1150.23,628.45 971.91,644.04"/>
    </edge>
    <edge id="91" from="66" to="68" priority="-1">
        <lane id="91_0" index="0" speed="13.89" length="40.96" shape="1166.92,623.71 1207.65,619.38"/>
    </edge>
    <edge id="92" from="68" to="66" priority="-1">
        <lane id="92_0" index="0" allow="bus" speed="13.89" length="40.96" shape="1207.99,622.56 1167.26,626.89"/>
    </edge>
    <edge id="93" from="31" to="24" priority="-1" spreadType="center">
        <lane id="93_0" index="0" speed="13.89" length="165.71" shape="744.93,215.76 690.38,59.29"/>
    </edge>
    <edge id="97" from="61" to="32" priority="-1" spreadType="center">
        <lane id="97_0" index="0" speed="13.89" length="435.25" shape="932.72,628.11 795.95,214.91"/>
    </edge>
    <edge id="m1" from="56m" to="21m" priority="-1" spreadType="center">
        <lane id="m1_0" index="0" speed="13.89" length="17.38" shape="421.21,514.08 431.69,500.21"/>
    </edge>
    <edge id="m2" from="78" to="43" priority="-1" spreadType="center" shape="1435.97,1076.22 1447.60,1062.94 1459.65,1058.24">
        <lane id="m2_0" index="0" speed="13.89" length="26.36" shape="1436.49,1075.63 1447.60,1062.94 1456.44,1059.49"/>
    </edge>
    <edge id="m90" from="61" to="62" priority="-1">
        <lane id="m90_0" index="0" speed="13.89" length="23.43" shape="939.70,635.48 962.62,640.35"/>
    </edge>
    <edge id="m91" from="62" to="61" priority="-1">
        <lane id="m91_0" index="0" allow="bus" speed="13.89" length="23.43" shape="961.96,643.48 939.04,638.61"/>
    </edge>

    <tlLogic id="209" type="static" programID="0" offset="0">
        <phase duration="42" state="GrGGGGg"/>
        <phase duration="3"  state="GryGGyy"/>
        <phase duration="42" state="GGrGGrr"/>
        <phase duration="3"  state="GyrGGrr"/>
    </tlLogic>
    <tlLogic id="210" type="static" programID="0" offset="0">
        <phase duration="17" state="rrrGGGGGrrrrrrGGrrrr"/>
        <phase duration="3"  state="rrryyyyyrrrrrryyrrrr"/>
        <phase duration="17" state="GGgrrrrrGGgrrrrrGGGG"/>
        <phase duration="3"  state="yygrrrrryygrrrrrGGGG"/>
        <phase duration="6"  state="rrGrrrrrrrGrrrrrGGGG"/>
        <phase duration="3"  state="rryrrrrrrryrrrrryyyy"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="17" state="GrrrrrrrrrrGGGrrGGGG"/>
        <phase duration="3"  state="Grrrrrrrrrryyyrryyyy"/>
        <phase duration="17" state="GGrGrrrrrrrrrrGGrrrr"/>
        <phase duration="3"  state="yyrGrrrrrrrrrrGGrrrr"/>
    </tlLogic>
    <tlLogic id="219" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGrrrrGGggrrrrr"/>
        <phase duration="3"  state="yyyrrrrGGggrrrrr"/>
        <phase duration="6"  state="rrrrrrrGGGGrrrrr"/>
        <phase duration="3"  state="rrrrrrryyyyrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="32" state="rrrGGGgrrrrGGGGg"/>
        <phase duration="3"  state="rrryyygrrrryyyyg"/>
        <phase duration="6"  state="rrrrrrGrrrrrrrrG"/>
        <phase duration="3"  state="rrrrrryrrrrrrrry"/>
    </tlLogic>
    <tlLogic id="220" type="static" programID="0" offset="0">
        <phase duration="19" state="GGGrrrrrGGGrr"/>
        <phase duration="3"  state="yyyrrrrryyyrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrr"/>
        <phase duration="19" state="rrrGGrrrGGGrr"/>
        <phase duration="3"  state="rrryyrrryyyrr"/>
        <phase duration="19" state="rrrrrrrGrrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrr"/>
        <phase duration="19" state="rrrrrGGrGGGGG"/>
        <phase duration="3"  state="rrrrryyryyyyy"/>
        <phase duration="1"  state="rrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="221" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrrrGGGGGGGrrrrrGGG"/>
        <phase duration="3"  state="yyyrrrryyyyyyyrrrrryyy"/>
        <phase duration="42" state="rrrGGGGrrrrrrrGGGGGrrr"/>
        <phase duration="3"  state="rrryyyyrrrrrrryyyyyrrr"/>
    </tlLogic>
    <tlLogic id="235" type="static" programID="0" offset="0">
        <phase duration="15" state="GGGGGrrrrrrrrrrrrrrrGGrrr"/>
        <phase duration="3"  state="yyyyyrrrrrrrrrrrrrrryyrrr"/>
        <phase duration="15" state="rrrrrGGGGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrrrryyyyyrrrrrrrrGGrrrrr"/>
        <phase duration="15" state="rrrrrrrrrrGGGGrrrrGGrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrryyyyrrrryyrrrrr"/>
        <phase duration="15" state="rrrrrrrrrrrrrrGGGGrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrrryyyyrrrrrrr"/>
        <phase duration="15" state="rrrrrrrrrrrrrrrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrrrrrrrrrrrrrrryyy"/>
    </tlLogic>
    <tlLogic id="273" type="static" programID="0" offset="0">
        <phase duration="38" state="GGgrrrGGg"/>
        <phase duration="3"  state="yygrrryyg"/>
        <phase duration="6"  state="rrGrrrrrG"/>
        <phase duration="3"  state="rryrrrrry"/>
        <phase duration="37" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>

    <junction id="0" type="priority" x="1416.60" y="817.04" incLanes="122_0 122_1 122_2" intLanes=":0_0_0 :0_0_1 :0_2_0 :0_2_1" shape="1417.80,823.32 1419.57,817.17 1419.61,816.52 1416.41,809.39 1414.38,809.22 1412.90,809.50 1411.69,810.04 1410.47,810.67 1408.97,811.21 1406.91,811.46 1407.14,821.06 1409.45,821.08 1411.16,821.25 1412.55,821.58 1413.92,822.04 1415.57,822.62">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1" type="traffic_light" x="1498.87" y="847.16" incLanes="201c_0 201c_1 201c_2 1_0 1_1" intLanes=":1_0_0 :1_0_1 :1_0_2 :1_3_0 :1_3_1" shape="1505.35,841.29 1496.06,838.88 1495.25,840.54 1494.65,840.99 1493.93,841.19 1493.09,841.13 1492.12,840.82 1489.62,846.71 1491.97,848.11 1492.71,848.92 1493.17,849.82 1493.35,850.79 1493.23,851.84 1502.58,854.02">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="11000" cont="0"/>
        <request index="3" response="00111" foes="00111" cont="0"/>
        <request index="4" response="00110" foes="00110" cont="0"/>
    </junction>
    <junction id="10" type="priority" x="611.57" y="929.48" incLanes="83_0" intLanes=":10_0_0 :10_0_1 :10_0_2" shape="610.69,933.78 613.62,932.51 613.19,929.42 613.53,928.24 613.86,927.05 613.93,925.68 613.47,923.95 604.60,927.64 606.54,930.12 607.62,930.72 608.72,931.31 609.76,932.23">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="11" type="priority" x="301.50" y="164.07" incLanes="13_0" intLanes=":11_0_0 :11_0_1" shape="304.05,181.36 309.95,178.90 301.98,163.53 299.02,164.73 300.29,168.20 301.03,170.84 301.50,173.06 301.98,175.28 302.74,177.91">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="114-end" type="priority" x="780.75" y="1350.19" incLanes="114_0 114_1 114_2" intLanes=":114-end_0_0" shape="780.75,1350.19 784.43,1359.06 780.75,1350.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="12" type="traffic_light" x="323.63" y="227.57" incLanes="103_0 103_1 15_0 104_0 104_1" intLanes=":12_0_0 :12_1_0 :12_9_0 :12_3_0 :12_4_0 :12_5_0 :12_6_0 :12_7_0 :12_10_0" shape="321.53,238.95 330.36,235.19 329.93,233.20 330.17,232.57 330.72,232.16 331.58,231.99 332.75,232.05 333.62,225.71 330.66,224.12 329.15,222.43 327.62,220.15 326.08,217.27 324.51,213.80 315.03,217.81 316.19,221.21 316.57,223.99 316.15,226.16 314.93,227.71 312.93,228.65 310.12,228.97 310.14,232.17 312.81,232.35 315.17,232.91 317.23,233.85 318.97,235.17 320.40,236.87">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="100110000" cont="0"/>
        <request index="2" response="011000000" foes="011110000" cont="1"/>
        <request index="3" response="010000000" foes="010000000" cont="0"/>
        <request index="4" response="110000111" foes="110000111" cont="0"/>
        <request index="5" response="110000110" foes="110000110" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000011" foes="000110011" cont="1"/>
    </junction>
    <junction id="13" type="priority" x="430.94" y="242.32" incLanes="38_0 16_0" intLanes=":13_0_0 :13_1_0 :13_4_0 :13_3_0" shape="431.42,250.56 434.52,249.76 434.40,247.66 434.76,246.98 435.39,246.54 436.30,246.35 437.48,246.40 438.31,240.06 436.23,239.65 434.44,238.99 432.92,238.09 431.69,236.96 430.73,235.57 430.06,233.95 427.00,234.88 427.21,236.95 426.88,237.62 426.27,238.04 425.38,238.22 424.20,238.16 423.33,244.50 425.43,244.93 427.24,245.59 428.74,246.48 429.93,247.61 430.83,248.97">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0000" foes="0100" cont="0"/>
    </junction>
    <junction id="131-begin" type="dead_end" x="1518.38" y="105.50" incLanes="" intLanes="" shape="1516.79,105.33 1519.97,105.67"/>
    <junction id="133-begin" type="priority" x="1759.44" y="530.32" incLanes="134b_0" intLanes=":133-begin_0_0" shape="1759.44,530.32 1758.64,527.22 1759.44,530.32">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="135-begin" type="priority" x="927.88" y="1098.75" incLanes="136_0" intLanes=":135-begin_0_0" shape="927.88,1098.75 930.83,1097.50 927.88,1098.75">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="137-begin" type="priority" x="456.81" y="1073.44" incLanes="138_0" intLanes=":137-begin_0_0" shape="456.81,1073.44 458.03,1076.40 456.81,1073.44">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="15" type="traffic_light" x="798.63" y="778.69" incLanes="18_0 18_1 191_0 72[1]_0 72[1]_1" intLanes=":15_0_0 :15_0_1 :15_2_0 :15_3_0 :15_4_0 :15_5_0 :15_5_1" shape="804.88,821.10 810.74,818.54 809.52,813.02 810.98,809.04 814.57,806.51 819.74,805.33 825.91,805.40 832.54,806.62 833.06,800.14 824.03,797.65 816.62,795.38 810.81,793.33 806.62,791.49 804.04,789.87 803.08,788.48 799.90,788.87 799.95,792.34 799.18,795.51 797.60,798.36 795.21,800.91 792.01,803.15 788.00,805.09 793.80,819.80 796.60,818.85 799.02,818.37 801.06,818.35 802.71,818.80 803.98,819.72">
        <request index="0" response="0000000" foes="0000000" cont="0"/>
        <request index="1" response="0000000" foes="0010000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="0100000" foes="0100000" cont="0"/>
        <request index="4" response="1100010" foes="1100010" cont="0"/>
        <request index="5" response="0000000" foes="0011000" cont="0"/>
        <request index="6" response="0000000" foes="0010100" cont="0"/>
    </junction>
    <junction id="16" type="priority" x="666.63" y="853.07" incLanes="17_0 17_1" intLanes=":16_0_0 :16_0_1 :16_0_2" shape="665.84,856.32 665.15,849.96 657.44,851.03 658.11,860.61 661.09,859.47 661.98,858.53 662.86,857.58 664.05,856.79">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="165-begin" type="dead_end" x="1764.19" y="672.44" incLanes="" intLanes="" shape="1764.30,670.84 1764.08,674.04"/>
    <junction id="166-end" type="dead_end" x="1764.44" y="668.94" incLanes="166_0" intLanes="" shape="1764.55,667.34 1764.33,670.54"/>
    <junction id="17" type="priority" x="820.88" y="849.19" incLanes="181_0 181_1" intLanes=":17_0_0 :17_0_1" shape="816.89,848.25 822.73,845.63 821.18,842.54 815.32,845.10">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="18" type="priority" x="465.94" y="377.25" incLanes="51_0 220_0 50_0 20_0" intLanes=":18_0_0 :18_1_0 :18_2_0 :18_3_0 :18_4_0 :18_5_0" shape="468.47,389.07 471.41,387.81 470.57,385.65 470.04,383.90 469.84,382.56 469.96,381.62 470.40,381.10 471.16,380.99 471.80,374.62 468.90,373.91 467.79,373.28 466.89,372.46 466.23,371.46 465.78,370.27 462.68,371.07 462.76,372.54 462.52,373.02 462.07,373.34 461.44,373.49 460.61,373.48 459.95,379.84 463.03,381.09 464.48,382.40 465.87,384.16 467.20,386.39">
        <request index="0" response="000100" foes="010100" cont="0"/>
        <request index="1" response="101100" foes="101100" cont="0"/>
        <request index="2" response="000000" foes="010011" cont="0"/>
        <request index="3" response="100000" foes="100010" cont="0"/>
        <request index="4" response="100101" foes="100101" cont="0"/>
        <request index="5" response="000000" foes="011010" cont="0"/>
    </junction>
    <junction id="19" type="priority" x="383.81" y="368.69" incLanes="21b_0 19_0 24_0" intLanes=":19_0_0 :19_0_1 :19_7_0 :19_3_0 :19_4_0 :19_5_0 :19_6_0" shape="380.37,379.70 388.81,375.91 388.34,373.92 388.57,373.27 389.12,372.85 389.98,372.65 391.15,372.67 391.81,366.31 388.42,365.56 387.07,364.93 385.96,364.13 385.09,363.16 384.45,362.02 375.62,365.79">
        <request index="0" response="0000000" foes="0010000" cont="0"/>
        <request index="1" response="0000000" foes="0010000" cont="0"/>
        <request index="2" response="1100000" foes="1110000" cont="1"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="1000111" foes="1000111" cont="0"/>
        <request index="5" response="0000000" foes="0000100" cont="0"/>
        <request index="6" response="0000000" foes="0011100" cont="0"/>
    </junction>
    <junction id="195-begin" type="dead_end" x="990.56" y="0.00" incLanes="" intLanes="" shape="984.14,1.14 987.29,0.58"/>
    <junction id="1b" type="traffic_light" x="1485.04" y="841.29" incLanes="1b_0 1b_1 203[1]_0 203[1]_1 203[1]_2" intLanes=":1b_0_0 :1b_0_1 :1b_2_0 :1b_2_1 :1b_2_2" shape="1492.07,847.75 1494.57,841.86 1492.39,840.14 1491.80,838.89 1491.53,837.37 1491.60,835.60 1491.99,833.57 1482.70,831.17 1481.69,833.19 1480.93,833.78 1479.99,834.09 1478.89,834.12 1477.62,833.87 1475.85,840.02 1477.81,841.40 1478.34,842.56 1478.58,844.05 1478.51,845.85 1478.14,847.97 1487.50,850.09 1488.40,848.10 1489.09,847.55 1489.93,847.32 1490.92,847.38">
        <request index="0" response="11100" foes="11100" cont="0"/>
        <request index="1" response="11100" foes="11100" cont="0"/>
        <request index="2" response="00000" foes="00011" cont="0"/>
        <request index="3" response="00000" foes="00011" cont="0"/>
        <request index="4" response="00000" foes="00011" cont="0"/>
    </junction>
    <junction id="1c" type="traffic_light" x="1504.51" y="825.41" incLanes="201_0 201_1 201_2 4_0" intLanes=":1c_0_0 :1c_1_0 :1c_1_1 :1c_1_2 :1c_4_0" shape="1513.08,828.39 1513.58,825.23 1511.49,824.45 1510.85,823.79 1510.48,822.94 1510.38,821.92 1510.55,820.71 1501.20,818.51 1499.96,821.51 1499.03,822.57 1497.91,823.33 1496.58,823.80 1495.05,823.98 1495.11,827.18 1497.22,827.57 1497.86,828.09 1498.22,828.84 1498.30,829.80 1498.11,830.98 1507.40,833.39 1508.68,830.31 1509.55,829.31 1510.58,828.65 1511.75,828.34">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="2" type="priority" x="1431.00" y="815.44" incLanes="3_0 3_1" intLanes=":2_0_0 :2_0_1 :2_0_2" shape="1440.32,821.98 1441.99,812.53 1439.00,812.44 1437.93,812.65 1436.87,812.86 1435.59,812.93 1433.89,812.73 1432.68,819.02 1435.56,819.97 1436.50,820.52 1437.44,821.07 1438.64,821.57">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="203-begin" type="dead_end" x="1767.66" y="1335.26" incLanes="" intLanes="" shape="1770.51,1331.40 1764.81,1339.12"/>
    <junction id="204-end" type="dead_end" x="1817.58" y="1347.94" incLanes="204[1][1]_0 204[1][1]_1 204[1][1]_2" intLanes="" shape="1820.40,1344.05 1814.76,1351.83"/>
    <junction id="204c" type="traffic_light" x="1457.38" y="1043.50" incLanes="204a[0]_0 204a[0]_1 204a[0]_2" intLanes=":204c_0_0 :204c_0_1 :204c_0_2 :204c_3_0 :204c_3_1" shape="1459.44,1057.05 1467.82,1052.37 1465.98,1049.23 1464.53,1046.92 1463.36,1045.00 1462.36,1043.01 1461.42,1040.50 1460.44,1037.01 1451.13,1039.36 1451.74,1042.24 1452.02,1044.86 1451.99,1047.21 1451.64,1049.29 1450.98,1051.10 1450.00,1052.65 1454.98,1056.67 1456.59,1055.33 1457.35,1055.21 1458.08,1055.45 1458.77,1056.07">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="209-end" type="dead_end" x="1678.38" y="80.38" incLanes="209_0 209_1 209_2" intLanes="" shape="1670.90,78.51 1680.21,80.84"/>
    <junction id="20a" type="priority" x="437.54" y="537.82" incLanes="77[1][0]_0 77[1][0]_1" intLanes=":20a_0_0 :20a_1_0 :20a_1_1" shape="434.50,541.41 440.89,541.13 440.89,539.24 441.01,538.58 441.25,537.95 441.63,537.22 442.18,536.29 436.69,533.01 435.73,534.08 435.16,534.36 434.54,534.46 433.86,534.39 433.13,534.15 431.85,537.08 433.26,538.05 433.76,538.71 434.14,539.49 434.38,540.39">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="20b" type="priority" x="442.76" y="529.10" incLanes="56b_0 56b_1 77ab_0 77ab_1" intLanes=":20b_0_0 :20b_0_1 :20b_2_0 :20b_2_1" shape="447.32,530.16 444.11,524.62 442.76,524.98 441.90,524.96 440.90,524.80 439.78,524.51 438.53,524.08 436.27,530.07 437.15,530.63 437.36,530.98 437.42,531.39 437.32,531.85 437.07,532.37 442.56,535.66 443.93,533.25 444.46,532.42 445.10,531.70 446.00,530.98">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="20c" type="priority" x="450.67" y="524.52" incLanes="77bc_0 77bc_1" intLanes=":20c_0_0 :20c_1_0 :20c_1_1" shape="457.28,525.54 455.12,519.52 452.70,519.74 451.56,519.34 450.47,518.60 449.42,517.52 448.42,516.10 445.70,517.78 446.80,520.43 446.85,521.56 446.54,522.55 445.90,523.42 444.92,524.15 448.13,529.69 449.99,528.63 451.38,527.87 452.56,527.31 453.77,526.81 455.27,526.27">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="21" type="priority" x="420.50" y="450.32" incLanes="22_0" intLanes=":21_0_0 :21_0_1" shape="419.40,455.29 425.13,452.44 423.46,450.00 422.68,449.27 421.91,448.53 421.14,447.54 420.34,446.05 417.42,447.36 418.27,450.26 418.35,451.35 418.45,452.44 418.74,453.69">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="210-begin" type="dead_end" x="1691.94" y="85.07" incLanes="" intLanes="" shape="1687.25,84.07 1696.63,86.07"/>
    <junction id="212-begin" type="dead_end" x="524.94" y="74.13" incLanes="" intLanes="" shape="524.44,72.61 525.44,75.65"/>
    <junction id="21m" type="priority" x="434.50" y="496.50" incLanes="21a_0 m1_0" intLanes=":21m_0_0 :21m_1_0" shape="435.57,501.30 438.30,499.63 436.81,497.22 436.31,496.36 435.86,495.48 435.35,494.39 434.71,492.89 431.76,494.14 432.01,495.66 431.88,496.48 431.57,497.36 431.08,498.28 430.42,499.25 432.97,501.18 433.88,500.37 434.32,500.29 434.75,500.41 435.17,500.75">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="220-begin" type="dead_end" x="617.00" y="413.94" incLanes="" intLanes="" shape="617.70,412.50 616.30,415.38"/>
    <junction id="222-end" type="dead_end" x="979.38" y="840.57" incLanes="222_0" intLanes="" shape="977.81,840.88 980.95,840.26"/>
    <junction id="224-begin" type="dead_end" x="1061.81" y="1193.50" incLanes="" intLanes="" shape="1063.37,1193.13 1060.25,1193.87"/>
    <junction id="23" type="priority" x="522.06" y="713.69" incLanes="67_0 67_1 79_0" intLanes=":23_0_0 :23_1_0 :23_2_0 :23_3_0 :23_3_1 :23_6_0" shape="528.63,736.57 540.77,731.61 539.50,728.37 538.58,725.74 538.01,723.73 537.80,722.34 537.95,721.57 538.45,721.42 539.17,718.30 536.69,717.38 534.30,715.76 531.98,713.46 529.76,710.48 527.62,706.81 525.56,702.46 517.91,705.69 519.28,709.59 519.76,712.63 519.34,714.81 518.02,716.13 515.81,716.59 512.69,716.19 511.96,719.31 515.41,720.48 518.59,722.34 521.50,724.87 524.15,728.09 526.53,731.99">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="24" type="priority" x="692.81" y="66.25" incLanes="93_0" intLanes=":24_0_0 :24_1_0" shape="688.87,59.81 691.89,58.76 692.21,57.26 693.27,57.28 694.92,57.81 697.17,58.84 700.01,60.39 701.61,57.61 698.16,55.87 695.34,54.69 693.03,53.64 691.09,52.27 689.40,50.13 687.84,46.79 684.84,47.91">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="25" type="priority" x="644.56" y="91.19" incLanes="206_0" intLanes=":25_0_0 :25_1_0" shape="644.90,96.85 647.91,95.77 644.47,85.29 641.41,86.21 641.61,88.44 641.29,89.32 640.70,90.04 639.82,90.60 638.66,91.00 639.43,94.11 641.87,93.96 642.86,94.28 643.69,94.87 644.37,95.73">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="25-begin" type="dead_end" x="180.44" y="663.63" incLanes="26_0" intLanes="" shape="179.34,671.80 179.77,668.62"/>
    <junction id="26" type="priority" x="1602.33" y="570.96" incLanes="133_0 134_0 165_0" intLanes=":26_0_0 :26_0_1 :26_0_2 :26_3_0 :26_4_0 :26_4_1 :26_6_0 :26_7_0" shape="1608.08,572.78 1606.48,566.59 1588.84,570.56 1591.51,583.09 1593.58,583.06 1594.22,583.44 1594.59,584.08 1594.70,584.99 1594.54,586.16 1601.11,587.63 1602.16,583.37 1603.26,579.83 1604.40,576.99 1605.58,574.88 1606.81,573.47">
        <request index="0" response="00000000" foes="01110000" cont="0"/>
        <request index="1" response="00000000" foes="01100000" cont="0"/>
        <request index="2" response="00000000" foes="01000000" cont="0"/>
        <request index="3" response="00000000" foes="01000000" cont="0"/>
        <request index="4" response="00000001" foes="00000001" cont="0"/>
        <request index="5" response="00000011" foes="00000011" cont="0"/>
        <request index="6" response="00001111" foes="00001111" cont="0"/>
        <request index="7" response="00000000" foes="00000000" cont="0"/>
    </junction>
    <junction id="27" type="traffic_light" x="1573.69" y="569.00" incLanes="31_0 31_1 31_2 43[1]_0 43[1]_1 43[1]_2 46_0 46_1 46_2 34_0 34_1 34_2" intLanes=":27_0_0 :27_1_0 :27_14_0 :27_3_0 :27_4_0 :27_4_1 :27_4_2 :27_15_0 :27_8_0 :27_9_0 :27_16_0 :27_11_0 :27_11_1 :27_17_0" shape="1580.33,585.47 1577.77,572.79 1575.81,572.33 1575.32,571.35 1575.15,569.87 1575.31,567.90 1575.79,565.43 1550.87,559.27 1549.33,561.59 1547.89,562.55 1545.99,563.38 1543.65,564.07 1540.86,564.63 1543.01,577.39 1544.81,578.52 1545.09,580.27 1544.96,582.79 1544.42,586.11 1543.47,590.21 1568.70,596.93 1569.73,593.96 1571.12,591.42 1572.87,589.30 1574.99,587.60 1577.48,586.33">
        <request index="0"  response="00000000010000" foes="00010000010000" cont="0"/>
        <request index="1"  response="11100011110000" foes="11110011110000" cont="0"/>
        <request index="2"  response="10001011110000" foes="10001011110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10001000000000" cont="0"/>
        <request index="4"  response="00010000000100" foes="10011000000111" cont="0"/>
        <request index="5"  response="00010000000100" foes="10011000000110" cont="0"/>
        <request index="6"  response="00010000000100" foes="10011000000110" cont="0"/>
        <request index="7"  response="01110000000100" foes="01111000000110" cont="1"/>
        <request index="8"  response="00100000000000" foes="00100000000000" cont="0"/>
        <request index="9"  response="11100011111000" foes="11100011111100" cont="0"/>
        <request index="10" response="11100011110011" foes="11100011110011" cont="1"/>
        <request index="11" response="00010000000000" foes="00011110000010" cont="0"/>
        <request index="12" response="00010000000000" foes="00011010000010" cont="0"/>
        <request index="13" response="00010001111100" foes="00011001111110" cont="1"/>
    </junction>
    <junction id="28" type="priority" x="698.00" y="239.25" incLanes="39_0 32_0 36_0" intLanes=":28_0_0 :28_1_0 :28_2_0 :28_3_0" shape="704.19,240.53 702.14,234.47 699.93,234.74 699.01,234.46 698.23,233.89 697.57,233.04 697.05,231.90 694.04,232.99 694.36,235.16 694.10,236.03 693.55,236.75 692.72,237.33 691.60,237.76 693.38,243.91">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1001" foes="1001" cont="0"/>
        <request index="3" response="0000" foes="0110" cont="0"/>
    </junction>
    <junction id="28-end" type="dead_end" x="640.31" y="38.57" incLanes="28_0" intLanes="" shape="640.72,40.12 639.90,37.02"/>
    <junction id="29" type="priority" x="1529.63" y="663.50" incLanes="202_0 202_1 202_2" intLanes=":29_0_0 :29_0_1 :29_0_2" shape="1538.21,648.89 1528.91,646.49 1526.88,654.58 1536.20,656.88">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="3" type="traffic_light" x="1489.07" y="825.69" incLanes="2_0 2_1 2_2 203[1]b_0 203[1]b_1 203[1]b_2" intLanes=":3_0_0 :3_0_1 :3_0_2 :3_3_0 :3_4_0 :3_4_1 :3_4_2" shape="1498.24,827.12 1498.18,823.92 1496.21,823.36 1495.64,822.63 1495.35,821.59 1495.34,820.25 1495.61,818.61 1486.26,816.47 1485.30,818.44 1484.53,819.05 1483.56,819.42 1482.40,819.53 1481.04,819.40 1479.38,828.86 1481.35,829.63 1481.95,830.27 1482.29,831.08 1482.36,832.06 1482.17,833.20 1491.47,835.60 1492.26,833.03 1493.18,830.93 1494.25,829.28 1495.44,828.10 1496.77,827.38">
        <request index="0" response="0000000" foes="0010000" cont="0"/>
        <request index="1" response="0000000" foes="0110000" cont="0"/>
        <request index="2" response="0000000" foes="1110000" cont="0"/>
        <request index="3" response="0000000" foes="1110000" cont="0"/>
        <request index="4" response="0001111" foes="0001111" cont="0"/>
        <request index="5" response="0001110" foes="0001110" cont="0"/>
        <request index="6" response="0001100" foes="0001100" cont="0"/>
    </junction>
    <junction id="30" type="priority" x="570.50" y="260.56" incLanes="35_0 44_0 37_0 218_0" intLanes=":30_0_0 :30_1_0 :30_6_0 :30_3_0 :30_4_0 :30_7_0" shape="576.29,262.77 576.32,256.37 574.17,255.94 573.40,255.40 572.84,254.66 572.49,253.70 572.34,252.52 569.14,252.64 568.81,255.11 568.31,255.92 567.60,256.45 566.66,256.71 565.50,256.68 564.67,263.03 566.91,263.75 567.68,264.38 568.20,265.20 568.49,266.20 568.55,267.39 571.74,267.55 572.36,264.89 573.00,263.96 573.87,263.30 574.97,262.90">
        <request index="0" response="110100" foes="110100" cont="0"/>
        <request index="1" response="000000" foes="101000" cont="0"/>
        <request index="2" response="010000" foes="011001" cont="1"/>
        <request index="3" response="100110" foes="100110" cont="0"/>
        <request index="4" response="000000" foes="000101" cont="0"/>
        <request index="5" response="000010" foes="001011" cont="1"/>
    </junction>
    <junction id="30-end" type="dead_end" x="631.94" y="48.82" incLanes="30_0" intLanes="" shape="630.41,49.28 633.47,48.36"/>
    <junction id="31" type="priority" x="747.31" y="222.57" incLanes="42_0 40_0" intLanes=":31_0_0 :31_1_0 :31_2_0 :31_3_0 :31_5_0" shape="749.35,233.97 752.41,233.03 751.78,230.57 751.49,228.49 751.55,226.77 751.95,225.44 752.70,224.48 753.80,223.89 751.89,217.78 749.46,218.07 748.48,217.79 747.65,217.22 746.97,216.37 746.45,215.23 743.42,216.28 743.73,218.52 743.46,219.44 742.91,220.21 742.07,220.85 740.95,221.34 743.00,227.41 745.46,227.54 746.56,228.38 747.57,229.73 748.50,231.59">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00011" foes="00011" cont="1"/>
    </junction>
    <junction id="32" type="priority" x="793.69" y="208.07" incLanes="97_0 159_0 48_0 41_0" intLanes=":32_0_0 :32_1_0 :32_2_0 :32_3_0 :32_4_0 :32_5_0" shape="794.43,215.41 797.47,214.40 797.24,212.14 797.58,211.21 798.22,210.41 799.17,209.75 800.42,209.22 798.41,203.14 795.96,202.69 794.79,201.50 793.67,199.66 792.58,197.17 791.53,194.04 788.47,194.96 789.30,198.18 789.73,200.89 789.76,203.10 789.39,204.80 788.62,205.99 787.44,206.67 789.35,212.78 791.61,212.54 792.53,212.84 793.31,213.42 793.94,214.27">
        <request index="0" response="000100" foes="010100" cont="0"/>
        <request index="1" response="101100" foes="101100" cont="0"/>
        <request index="2" response="000000" foes="010011" cont="0"/>
        <request index="3" response="100000" foes="100010" cont="0"/>
        <request index="4" response="100101" foes="100101" cont="0"/>
        <request index="5" response="000000" foes="011010" cont="0"/>
    </junction>
    <junction id="33" type="priority" x="1608.69" y="435.69" incLanes="210_0 210_1 210_2" intLanes=":33_0_0 :33_0_1 :33_0_2" shape="1606.78,439.13 1597.48,436.75 1594.72,446.61 1604.02,448.97">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="34" type="traffic_light" x="1579.38" y="473.19" incLanes="43[0]_0 43[0]_1 43[0]_2 117_0 113_0 113_1 113_2" intLanes=":34_0_0 :34_0_1 :34_0_2 :34_9_0 :34_4_0 :34_5_0 :34_6_0 :34_6_1 :34_6_2" shape="1598.85,469.29 1574.78,463.28 1573.68,465.87 1572.91,466.66 1571.99,467.12 1570.93,467.25 1569.72,467.05 1567.93,473.19 1569.93,474.60 1570.46,475.79 1570.67,477.30 1570.57,479.13 1570.16,481.28 1594.44,487.06">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="000000000" cont="0"/>
        <request index="2" response="000000000" foes="000000000" cont="0"/>
        <request index="3" response="111100000" foes="111100000" cont="1"/>
        <request index="4" response="001000000" foes="001000000" cont="0"/>
        <request index="5" response="000000000" foes="000001000" cont="0"/>
        <request index="6" response="000000000" foes="000011000" cont="0"/>
        <request index="7" response="000000000" foes="000001000" cont="0"/>
        <request index="8" response="000000000" foes="000001000" cont="0"/>
    </junction>
    <junction id="35" type="priority" x="541.13" y="116.75" incLanes="45_0" intLanes=":35_0_0 :35_1_0" shape="541.34,122.40 544.38,121.38 544.13,119.34 544.40,118.54 544.93,117.88 545.73,117.37 546.79,117.00 546.02,113.89 543.76,114.03 542.86,113.73 542.10,113.18 541.48,112.38 541.02,111.34 537.98,112.36">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="36" type="priority" x="514.38" y="73.75" incLanes="211_0" intLanes=":36_0_0" shape="527.61,81.39 530.65,80.37 529.30,76.63 528.02,73.63 526.79,71.37 525.63,69.85 524.53,69.08 523.49,69.04 524.49,72.08 525.65,74.14 526.29,76.26 526.87,78.48 527.34,80.35">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="37" type="priority" x="1472.56" y="585.50" incLanes="116_0" intLanes=":37_0_0 :37_0_1 :37_0_2" shape="1476.50,584.86 1474.95,575.38 1473.04,576.18 1472.05,577.54 1471.00,580.84 1470.01,582.21 1468.10,583.03 1468.64,586.18">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="38" type="priority" x="511.81" y="471.69" incLanes="75_0 82_0" intLanes=":38_0_0 :38_1_0" shape="527.88,470.90 530.24,468.74 516.98,456.16 514.52,458.22 515.65,461.39 515.35,463.29 514.46,465.40 512.99,467.72 510.93,470.26 513.33,472.38 515.90,469.89 518.42,468.30 520.88,467.60 523.27,467.81 525.61,468.91">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="39" type="priority" x="469.50" y="527.25" incLanes="53cd_0 53cd_1" intLanes=":39_0_0 :39_1_0 :39_1_1" shape="468.10,531.14 472.23,526.25 470.50,524.00 470.26,522.80 470.43,521.56 471.01,520.28 472.01,518.94 469.61,516.82 468.10,518.42 466.70,519.68 465.42,520.59 464.27,521.14 463.23,521.36 462.32,521.22 460.12,527.23 463.29,528.28 464.40,528.68 465.45,529.19 466.62,529.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="39a" type="priority" x="456.40" y="522.46" incLanes="59_0 59_1 77cd_0 77cd_1" intLanes=":39a_0_0 :39a_0_1 :39a_2_0 :39a_2_1" shape="458.00,526.45 460.19,520.44 458.53,519.51 458.09,518.95 457.76,518.27 457.42,517.43 456.95,516.39 451.22,519.24 451.45,520.09 451.38,520.44 451.19,520.75 450.87,521.00 450.43,521.20 452.60,527.23 454.57,526.41 455.30,526.14 456.03,526.03 456.89,526.12">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="4-end" type="dead_end" x="1640.81" y="890.75" incLanes="4c_0" intLanes="" shape="1641.23,889.21 1640.39,892.29"/>
    <junction id="40" type="priority" x="478.50" y="544.94" incLanes="77[0]_0 53[0]_0 53[0]_1" intLanes=":40_0_0 :40_1_0 :40_2_0 :40_2_1" shape="480.83,553.02 480.88,549.82 480.88,539.00 482.31,536.14 480.07,535.15 479.28,534.74 478.62,534.21 478.04,533.42 477.49,532.22 471.51,534.50 472.48,537.60 472.97,540.53 472.97,543.30 472.49,545.90 471.52,548.35 470.06,550.62 475.12,554.54 476.30,553.67 477.16,553.37 478.21,553.16 479.43,553.04">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="41" type="priority" x="471.44" y="554.07" incLanes="53[1][0]_0 53[1][0]_1" intLanes=":41_0_0 :41_1_0 :41_1_1" shape="467.85,563.03 471.05,562.98 470.96,561.28 470.97,560.66 471.09,560.08 471.38,559.45 471.92,558.69 466.85,554.77 465.44,556.08 464.80,556.38 464.12,556.65 463.36,557.04 462.46,557.73 466.70,562.52 467.33,562.14 467.55,562.15 467.71,562.31 467.81,562.60">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="42" type="priority" x="460.77" y="563.49" incLanes="127_0 127_1 53[1][1][0]_0 53[1][1][0]_1" intLanes=":42_0_0 :42_0_1 :42_2_0 :42_2_1" shape="459.39,568.78 465.36,566.47 465.27,565.01 465.57,564.21 466.09,563.37 466.84,562.48 467.81,561.55 463.57,556.75 462.05,557.45 460.99,557.58 459.71,557.58 458.23,557.44 456.54,557.16 455.32,563.45 456.73,564.23 457.42,564.99 458.09,566.01 458.75,567.27">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="43" type="priority" x="1466.06" y="1059.07" incLanes="204b[0]_0 204b[0]_1 204b[0]_2 m2_0" intLanes=":43_0_0 :43_0_1 :43_2_0 :43_2_1 :43_4_0" shape="1465.23,1066.90 1471.32,1064.93 1471.25,1062.78 1471.71,1061.81 1472.51,1060.92 1473.64,1060.10 1475.11,1059.36 1472.57,1053.48 1470.34,1053.61 1469.23,1053.05 1468.11,1052.06 1466.98,1050.66 1465.86,1048.85 1457.47,1053.52 1458.08,1055.43 1457.95,1056.22 1457.54,1056.92 1456.84,1057.51 1455.86,1058.00 1457.02,1060.98 1460.42,1060.67 1461.87,1061.37 1463.16,1062.64 1464.28,1064.49">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="44" type="traffic_light" x="1470.88" y="1073.94" incLanes="55b_0 55b_1 55b_2 204[1][0]_0 204[1][0]_1" intLanes=":44_0_0 :44_0_1 :44_0_2 :44_3_0 :44_3_1 :44_5_0 :44_5_1 :44_5_2 :44_8_0" shape="1464.58,1087.73 1474.18,1087.44 1474.23,1084.43 1474.57,1081.81 1475.21,1079.59 1476.13,1077.76 1477.35,1076.34 1478.86,1075.31 1474.56,1066.73 1473.20,1067.09 1472.65,1066.98 1472.18,1066.66 1471.79,1066.15 1471.49,1065.44 1465.40,1067.42 1465.95,1070.30 1465.68,1072.99 1464.59,1075.50 1462.68,1077.83 1459.94,1079.96 1456.37,1081.91 1462.19,1086.26 1463.49,1085.94 1463.95,1086.08 1464.28,1086.43 1464.49,1086.98">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="001100000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="000000000" foes="111100000" cont="0"/>
        <request index="4" response="000000000" foes="111100000" cont="0"/>
        <request index="5" response="000011111" foes="000011111" cont="0"/>
        <request index="6" response="000011110" foes="000011110" cont="0"/>
        <request index="7" response="000011100" foes="000011100" cont="0"/>
        <request index="8" response="000011000" foes="000011000" cont="0"/>
    </junction>
    <junction id="45" type="priority" x="393.00" y="511.00" incLanes="78[0]_0" intLanes=":45_0_0 :45_0_1" shape="395.70,515.33 397.81,509.29 394.90,508.71 393.82,508.73 392.75,508.74 391.49,508.58 389.87,508.08 388.72,511.06 391.36,512.52 392.19,513.24 393.02,513.95 394.10,514.65">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="46" type="priority" x="1328.50" y="397.82" incLanes="65_0 58[1]_0" intLanes=":46_0_0 :46_1_0 :46_6_0 :46_3_0 :46_4_0 :46_7_0" shape="1336.35,403.62 1338.26,397.52 1335.67,395.76 1334.96,394.35 1334.64,392.59 1334.72,390.48 1335.18,388.02 1332.08,387.24 1331.38,389.57 1330.57,391.41 1329.67,392.74 1328.66,393.58 1327.54,393.92 1326.32,393.76 1324.37,399.86 1327.06,401.33 1327.88,402.35 1328.34,403.56 1328.45,404.96 1328.20,406.55 1331.30,407.33 1332.41,404.74 1333.18,403.95 1334.09,403.51 1335.15,403.40">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="011000" foes="011000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="47" type="priority" x="1148.63" y="340.19" incLanes="57[0]_0 58[0]_0" intLanes=":47_0_0 :47_1_0" shape="1150.53,344.16 1152.48,338.06 1151.81,338.90 1151.65,339.77 1151.60,340.59 1151.63,341.09 1151.73,340.99 1148.63,340.19 1147.97,343.32 1148.93,343.57 1149.26,343.69 1149.59,343.82 1149.98,343.97">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="48" type="priority" x="1107.38" y="348.88" incLanes="173_0 57[1]_0 61_0" intLanes=":48_0_0 :48_4_0 :48_2_0 :48_3_0" shape="1111.31,361.27 1114.27,360.05 1114.37,357.59 1115.26,356.34 1116.70,355.08 1118.69,353.80 1121.24,352.52 1112.17,328.64 1109.65,329.48 1107.50,329.95 1105.72,330.04 1104.31,329.75 1103.27,329.09 1102.60,328.05 1096.64,330.40">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="1000" foes="1100" cont="1"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="49" type="priority" x="1351.44" y="316.69" incLanes="200_0" intLanes=":49_0_0" shape="1357.43,297.58 1354.33,296.80 1352.29,306.75 1355.39,307.53">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="49-end" type="dead_end" x="157.75" y="231.25" incLanes="49_0" intLanes="" shape="157.76,232.85 157.74,229.65"/>
    <junction id="5" type="dead_end" x="244.13" y="54.07" incLanes="" intLanes="" shape="238.90,61.12 240.80,58.55"/>
    <junction id="50" type="priority" x="1022.06" y="132.82" incLanes="62_0 195_0 160_0" intLanes=":50_0_0 :50_1_0 :50_4_0 :50_3_0" shape="1023.23,144.50 1029.18,142.15 1022.20,122.23 1019.18,123.27 1019.66,125.29 1019.64,127.08 1019.13,128.63 1018.12,129.96 1016.61,131.05 1014.60,131.91 1016.61,137.99 1018.94,138.18 1020.06,139.02 1021.15,140.36 1022.20,142.18">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0001" foes="1001" cont="1"/>
        <request index="3" response="0110" foes="0110" cont="0"/>
    </junction>
    <junction id="51" type="priority" x="1438.56" y="432.19" incLanes="118_0 131_0 66_0 120_0" intLanes=":51_0_0 :51_1_0 :51_2_0 :51_3_0 :51_4_0 :51_5_0 :51_9_0 :51_7_0 :51_8_0" shape="1444.52,437.26 1446.31,431.11 1443.81,429.58 1443.11,428.37 1442.78,426.87 1442.83,425.07 1443.24,422.98 1440.14,422.16 1439.45,424.13 1438.53,425.64 1437.39,426.68 1436.03,427.25 1434.44,427.35 1432.64,426.99 1430.73,433.10 1432.72,434.18 1433.30,434.95 1433.60,435.86 1433.62,436.91 1433.36,438.11 1439.47,440.02 1440.57,437.99 1441.34,437.39 1442.25,437.07 1443.31,437.02">
        <request index="0" response="000000000" foes="001001000" cont="0"/>
        <request index="1" response="000000000" foes="111011000" cont="0"/>
        <request index="2" response="000100000" foes="100100000" cont="0"/>
        <request index="3" response="001100011" foes="101100011" cont="0"/>
        <request index="4" response="011100010" foes="011100010" cont="0"/>
        <request index="5" response="000000000" foes="100011100" cont="0"/>
        <request index="6" response="000000011" foes="100011011" cont="1"/>
        <request index="7" response="000000010" foes="000010010" cont="0"/>
        <request index="8" response="001101110" foes="001101110" cont="0"/>
    </junction>
    <junction id="52" type="traffic_light" x="977.75" y="829.69" incLanes="171_0 69_0 69_1" intLanes=":52_0_0 :52_1_0 :52_1_1 :52_1_2" shape="983.88,836.55 983.88,826.95 981.87,826.84 980.21,826.53 978.91,826.00 977.96,825.26 977.36,824.32 977.12,823.16 973.93,823.32 973.04,826.23 971.80,827.24 970.03,827.97 967.72,828.40 964.88,828.55 964.88,834.95">
        <request index="0" response="0010" foes="0010" cont="0"/>
        <request index="1" response="0000" foes="0001" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="53" type="traffic_light" x="768.63" y="816.34" incLanes="74_0 72[0]_0 72[0]_1 72[0]_2" intLanes=":53_0_0 :53_1_0 :53_1_1" shape="772.38,818.28 769.99,812.34 768.21,812.42 767.15,812.05 765.98,811.41 764.69,810.50 763.30,809.31 761.14,811.67 761.91,812.71 761.95,813.17 761.75,813.58 761.32,813.95 760.65,814.27 764.10,823.23 765.97,822.38 767.25,821.58 768.25,820.78 769.25,819.98 770.53,819.15">
        <request index="0" response="010" foes="010" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="54" type="priority" x="552.06" y="565.57" incLanes="190_0 78[1][1]_0" intLanes=":54_0_0 :54_1_0 :54_2_0" shape="556.37,569.75 557.64,563.43 555.47,562.44 554.73,561.61 554.20,560.54 553.90,559.25 553.82,557.72 550.62,557.66 550.16,559.73 549.61,560.33 548.87,560.63 547.92,560.63 546.76,560.34 545.18,567.33">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="54-end" type="dead_end" x="1750.25" y="936.57" incLanes="54_0 54_1" intLanes="" shape="1748.98,933.63 1751.52,939.51"/>
    <junction id="55-begin" type="dead_end" x="1754.13" y="942.19" incLanes="" intLanes="" shape="1753.46,940.74 1754.80,943.64"/>
    <junction id="55m" type="priority" x="1496.87" y="1060.90" incLanes="55_0" intLanes=":55m_0_0 :55m_0_1 :55m_0_2" shape="1501.15,1060.69 1499.81,1057.78 1496.68,1058.32 1495.46,1058.04 1494.25,1057.77 1492.88,1057.80 1491.17,1058.39 1495.47,1066.97 1497.77,1064.89 1498.29,1063.78 1498.81,1062.68 1499.66,1061.64">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="56" type="priority" x="469.75" y="586.69" incLanes="80_0" intLanes=":56_0_0 :56_0_1" shape="469.54,590.26 472.49,589.03 471.75,586.15 471.72,585.08 471.70,584.00 471.52,582.73 471.02,581.10 465.05,583.41 466.52,586.04 467.26,586.85 468.00,587.65 468.76,588.70">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="56m" type="priority" x="417.15" y="519.44" incLanes="56a_0 56a_1" intLanes=":56m_0_0 :56m_1_0 :56m_1_1" shape="421.19,524.38 423.45,518.40 422.13,517.57 421.84,517.04 421.81,516.45 422.02,515.78 422.48,515.04 419.93,513.11 418.32,514.72 417.49,515.19 416.63,515.43 415.75,515.45 414.84,515.24 412.73,521.28">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="57" type="priority" x="644.50" y="996.25" incLanes="179_0 84_0 137_0" intLanes=":57_0_0 :57_5_0 :57_2_0 :57_3_0 :57_4_0" shape="652.65,996.66 650.44,990.66 648.11,990.83 647.07,990.37 646.11,989.53 645.24,988.32 644.45,986.74 635.28,990.70 636.07,993.65 635.97,994.83 635.55,995.82 634.81,996.61 633.74,997.22 636.17,1003.13">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="10000" foes="11000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10011" foes="10011" cont="0"/>
        <request index="4" response="00000" foes="01110" cont="0"/>
    </junction>
    <junction id="59" type="priority" x="886.06" y="627.53" incLanes="87[0]_0" intLanes=":59_0_0 :59_0_1" shape="890.00,628.21 891.09,621.91 887.96,622.21 885.79,623.40 884.46,623.77 882.66,623.71 882.12,626.87">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="6" type="priority" x="284.63" y="131.75" incLanes="14_0 10_0 8_0" intLanes=":6_4_0 :6_1_0 :6_2_0 :6_3_0" shape="284.55,145.70 293.32,142.15 292.92,140.15 293.18,139.51 293.74,139.11 294.61,138.94 295.77,139.02 296.70,132.68 292.19,131.79 288.27,130.52 284.94,128.86 282.19,126.81 280.04,124.38 278.47,121.57 275.53,122.81">
        <request index="0" response="1100" foes="1100" cont="1"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="60" type="priority" x="922.94" y="633.94" incLanes="20001+87[1][0]_0 20001+87[1][0]_1" intLanes=":60_0_0" shape="926.86,634.65 927.43,631.50 924.59,630.14 923.77,629.22 922.95,628.29 921.83,627.49 920.10,626.95 919.01,633.26">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="60-end" type="dead_end" x="1397.75" y="92.00" incLanes="60_0" intLanes="" shape="1396.16,91.81 1399.34,92.19"/>
    <junction id="61" type="priority" x="935.40" y="636.20" incLanes="m91_0 87[1][1]_0" intLanes=":61_0_0 :61_5_0 :61_6_0 :61_3_0 :61_4_0" shape="938.70,640.17 940.04,633.91 937.62,632.84 936.59,631.91 935.69,630.74 934.91,629.30 934.24,627.61 931.20,628.62 931.47,630.65 931.16,631.29 930.57,631.68 929.69,631.81 928.53,631.70 927.42,638.06">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="1"/>
        <request index="2" response="10000" foes="10000" cont="1"/>
        <request index="3" response="00000" foes="00010" cont="0"/>
        <request index="4" response="00000" foes="00110" cont="0"/>
    </junction>
    <junction id="62" type="priority" x="966.81" y="642.88" incLanes="90_0 m90_0" intLanes=":62_0_0 :62_1_0 :62_6_0 :62_3_0 :62_7_0 :62_8_0" shape="965.21,649.62 968.41,649.62 968.82,647.55 969.32,646.79 970.03,646.22 970.95,645.83 972.06,645.63 971.47,639.23 968.30,639.49 967.18,639.49 966.07,639.39 964.74,639.16 962.96,638.79 961.62,645.05 963.62,645.90 964.31,646.57 964.81,647.42 965.11,648.43">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="001000" foes="001000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="1"/>
        <request index="5" response="000010" foes="000010" cont="1"/>
    </junction>
    <junction id="63" type="traffic_light" x="874.28" y="625.54" incLanes="88_0 153_0 188_0" intLanes=":63_0_0 :63_1_0 :63_2_0" shape="877.34,629.32 878.41,622.99 876.65,621.43 875.64,619.69 874.54,617.29 873.35,614.25 872.08,610.57 869.04,611.57 870.03,614.78 870.70,617.38 871.04,619.39 871.05,620.79 870.74,621.59 870.11,621.79 869.31,628.14">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="000" foes="010" cont="0"/>
    </junction>
    <junction id="64" type="priority" x="1090.31" y="631.44" incLanes="89[0]_0" intLanes=":64_0_0 :64_0_1" shape="1094.28,631.12 1093.77,624.74 1090.81,625.81 1089.91,626.66 1089.01,627.51 1087.82,628.22 1086.05,628.62 1086.35,631.81">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="65" type="priority" x="1121.81" y="628.88" incLanes="20002+89[1][0]_0 20002+89[1][0]_1" intLanes=":65_0_0" shape="1125.79,628.57 1125.55,625.38 1122.45,624.79 1120.40,623.41 1119.11,622.92 1117.31,622.82 1117.83,629.20">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="66" type="priority" x="1163.44" y="625.69" incLanes="194_0 92_0 89[1][1]_0" intLanes=":66_0_0 :66_1_0 :66_2_0" shape="1156.12,641.11 1159.26,640.53 1158.92,637.15 1159.26,634.32 1160.28,632.04 1161.98,630.30 1164.37,629.12 1167.43,628.48 1166.75,622.12 1149.80,623.53 1150.37,630.04 1152.62,631.13 1153.61,632.65 1154.53,634.82 1155.37,637.64">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="68" type="priority" x="1203.38" y="621.44" incLanes="185_0 91_0" intLanes=":68_0_0 :68_1_0 :68_2_0" shape="1219.40,622.93 1218.71,616.57 1216.32,616.31 1215.31,615.77 1214.44,614.95 1213.69,613.86 1213.08,612.50 1210.07,613.61 1210.40,615.74 1210.12,616.53 1209.54,617.13 1208.66,617.55 1207.48,617.79 1208.16,624.15">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="7" type="priority" x="392.38" y="115.94" incLanes="33_0 212_0 9_0" intLanes=":7_0_0 :7_1_0 :7_2_0 :7_3_0" shape="392.96,123.31 396.02,122.38 395.78,120.09 396.08,119.16 396.66,118.38 397.51,117.74 398.64,117.26 396.61,111.16 386.03,114.61 387.98,120.71 390.23,120.46 391.13,120.75 391.89,121.32 392.49,122.18">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="70" type="priority" x="1285.06" y="612.63" incLanes="110_0 197_0 186_0" intLanes=":70_0_0 :70_1_0 :70_2_0" shape="1288.32,615.46 1287.48,609.08 1285.37,608.94 1284.72,608.50 1284.33,607.81 1284.21,606.88 1284.36,605.70 1281.23,605.02 1280.20,607.80 1279.44,608.82 1278.52,609.58 1277.43,610.10 1276.19,610.37 1276.88,616.73">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="000" foes="010" cont="0"/>
    </junction>
    <junction id="71" type="priority" x="1316.44" y="608.50" incLanes="109[0]_0" intLanes=":71_0_0 :71_0_1" shape="1320.40,608.04 1319.65,601.68 1316.73,602.86 1315.86,603.74 1315.00,604.63 1313.83,605.38 1312.08,605.85 1312.50,609.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="72" type="priority" x="1351.06" y="604.44" incLanes="109[1][0]+20003_0 109[1][0]+20003_1" intLanes=":72_0_0" shape="1355.03,603.99 1354.67,600.81 1351.56,600.33 1349.45,599.02 1348.15,598.58 1346.35,598.55 1347.09,604.91">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="73" type="priority" x="1386.00" y="600.50" incLanes="115_0 119_0 109[1][1]_0" intLanes=":73_0_0 :73_1_0 :73_2_0 :73_3_0" shape="1395.66,602.12 1394.56,595.77 1392.50,595.72 1391.90,595.33 1391.58,594.68 1391.55,593.78 1391.81,592.63 1385.70,590.73 1384.94,592.83 1384.07,594.57 1383.11,595.96 1382.04,596.99 1380.87,597.68 1379.59,598.00 1380.36,604.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="77-end" type="dead_end" x="0.00" y="364.94" incLanes="77[1][1]_0" intLanes="" shape="-0.58,366.43 0.58,363.45"/>
    <junction id="78" type="traffic_light" x="1425.56" y="1082.94" incLanes="203[0]_0 203[0]_1 203[0]_2 125_0 125_1 124_0 124_1 121_0" intLanes=":78_0_0 :78_1_0 :78_1_1 :78_1_2 :78_4_0 :78_4_1 :78_6_0 :78_6_1 :78_8_0 :78_9_0 :78_11_0" shape="1441.94,1100.99 1447.64,1093.26 1446.88,1092.51 1446.84,1092.24 1447.03,1092.04 1447.44,1091.91 1448.08,1091.86 1447.90,1085.46 1442.52,1085.36 1438.61,1084.71 1436.18,1083.52 1435.22,1081.77 1435.74,1079.48 1437.73,1076.64 1433.44,1073.17 1432.65,1073.90 1432.37,1073.93 1432.18,1073.73 1432.05,1073.31 1432.01,1072.67 1422.40,1070.93 1422.36,1073.96 1422.20,1076.49 1421.92,1078.52 1421.52,1080.06 1421.00,1081.09 1420.36,1081.63 1425.26,1093.46 1428.96,1093.53 1431.50,1094.48 1434.52,1096.04 1438.00,1098.21" rightOfWay="edgePriority">
        <request index="0"  response="00000000000" foes="00000010000" cont="0"/>
        <request index="1"  response="00000000000" foes="01111110000" cont="0"/>
        <request index="2"  response="00000000000" foes="01011110000" cont="0"/>
        <request index="3"  response="00000000000" foes="01011110000" cont="0"/>
        <request index="4"  response="00000001111" foes="00000001111" cont="0"/>
        <request index="5"  response="00000001110" foes="00001001110" cont="0"/>
        <request index="6"  response="00000101110" foes="01000101110" cont="0"/>
        <request index="7"  response="00000001110" foes="11000001110" cont="0"/>
        <request index="8"  response="00000000010" foes="00000000010" cont="0"/>
        <request index="9"  response="00011001110" foes="00011001110" cont="0"/>
        <request index="10" response="00010000000" foes="00010000000" cont="1"/>
    </junction>
    <junction id="78-begin" type="dead_end" x="3.31" y="360.69" incLanes="" intLanes="" shape="2.73,362.18 3.89,359.20"/>
    <junction id="79" type="priority" x="1174.31" y="827.32" incLanes="161_0 161_1 161_2" intLanes=":79_0_0 :79_1_0 :79_1_1 :79_1_2" shape="1195.60,831.30 1195.16,821.70 1191.77,821.01 1190.50,820.00 1189.52,818.55 1188.82,816.66 1188.40,814.33 1185.22,814.67 1185.19,816.96 1184.57,818.85 1183.37,820.34 1181.57,821.44 1179.19,822.14 1176.22,822.45 1176.54,832.05">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="8" type="priority" x="564.50" y="799.07" incLanes="68_0 68_1" intLanes=":8_0_0 :8_0_1 :8_0_2" shape="562.96,806.14 571.85,802.49 570.16,799.96 569.27,799.25 568.39,798.54 567.54,797.54 566.74,795.99 560.79,798.34 561.67,801.20 561.86,802.24 562.05,803.29 562.37,804.52">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="81" type="priority" x="852.00" y="919.94" incLanes="135_0 224[1]_0 180_0" intLanes=":81_0_0 :81_1_0 :81_2_0 :81_3_0 :81_4_0 :81_5_0 :81_7_0" shape="851.81,927.68 857.70,925.18 856.94,922.14 857.07,920.92 857.55,919.89 858.38,919.05 859.55,918.41 858.35,915.45 855.70,914.95 854.23,913.59 852.68,911.48 851.04,908.62 849.30,905.01 843.46,907.63 844.77,910.83 845.61,913.53 845.98,915.73 845.88,917.44 845.32,918.65 844.28,919.37 846.49,925.38 848.75,925.02 849.70,925.26 850.52,925.79 851.23,926.59">
        <request index="0" response="0001000" foes="0001000" cont="0"/>
        <request index="1" response="1101000" foes="1101000" cont="0"/>
        <request index="2" response="0000000" foes="1000000" cont="0"/>
        <request index="3" response="0000000" foes="1000011" cont="0"/>
        <request index="4" response="0000000" foes="0000000" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0001100" foes="0001110" cont="1"/>
    </junction>
    <junction id="82" type="traffic_light" x="778.00" y="613.44" incLanes="187_0 189[1][1]_0" intLanes=":82_0_0 :82_1_0 :82_2_0 :82_4_0" shape="779.01,621.49 782.18,621.10 782.35,618.95 782.80,618.25 783.50,617.79 784.46,617.58 785.65,617.63 786.45,611.28 774.62,609.45 773.29,615.71 776.21,616.84 777.28,617.70 778.11,618.77 778.68,620.03">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="1"/>
    </junction>
    <junction id="84" type="priority" x="565.88" y="568.34" incLanes="189[0]_0" intLanes=":84_0_0 :84_0_1" shape="569.78,569.18 571.12,562.92 567.98,563.09 566.87,563.65 565.76,564.21 564.42,564.54 562.61,564.42 561.98,567.56">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="85" type="priority" x="602.19" y="576.14" incLanes="189[1][0]+20000_0 189[1][0]+20000_1" intLanes=":85_0_0" shape="606.11,576.97 606.77,573.84 603.98,572.40 602.41,570.49 601.32,569.65 599.62,569.04 598.28,575.30">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="85-begin" type="dead_end" x="241.13" y="906.38" incLanes="" intLanes="" shape="242.12,911.08 240.14,901.68"/>
    <junction id="86" type="priority" x="564.00" y="387.08" incLanes="220b_0 219_0" intLanes=":86_0_0 :86_3_0 :86_2_0" shape="568.26,391.71 569.35,388.70 567.30,387.12 566.63,385.82 566.18,384.18 565.96,382.20 565.97,379.89 562.78,379.73 562.22,381.90 561.63,382.62 560.82,383.10 559.81,383.33 558.59,383.32 557.95,389.69 560.19,389.90 561.85,390.05 563.22,390.22 564.56,390.51 566.15,390.97">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="000" foes="010" cont="0"/>
    </junction>
    <junction id="86-end" type="dead_end" x="253.25" y="919.44" incLanes="86_0 86_1 86_2" intLanes="" shape="254.31,924.12 252.19,914.76"/>
    <junction id="87" type="priority" x="985.56" y="876.38" incLanes="224[0]_0" intLanes=":87_0_0 :87_1_0" shape="984.35,878.17 987.46,877.43 987.41,876.25 987.54,875.83 987.67,875.40 987.73,874.89 987.67,874.21 983.61,875.32">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="9" type="traffic_light" x="583.69" y="854.50" incLanes="12_0 12_1 12_2 71_0 71_1 71_2 11_0 11_1 11_2 85_0 85_1 85_2" intLanes=":9_0_0 :9_1_0 :9_1_1 :9_3_0 :9_4_0 :9_4_1 :9_16_0 :9_7_0 :9_8_0 :9_17_0 :9_17_1 :9_11_0 :9_12_0 :9_12_1 :9_12_2 :9_18_0" shape="582.09,873.54 594.53,868.30 594.11,866.23 594.37,865.48 594.93,864.93 595.80,864.56 596.97,864.40 595.80,844.17 593.63,843.99 591.59,843.20 589.67,841.79 587.89,839.76 586.23,837.12 584.71,833.87 570.54,839.72 571.22,842.46 571.06,843.45 570.56,844.18 569.74,844.64 568.57,844.85 569.89,867.18 572.82,867.21 575.39,867.65 577.60,868.50 579.46,869.77 580.95,871.45">
        <request index="0"  response="0000000000000000" foes="0000000000010000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111111000110000" cont="0"/>
        <request index="2"  response="1000000001000000" foes="1111011001110000" cont="0"/>
        <request index="3"  response="0000000100000000" foes="1000000100000000" cont="0"/>
        <request index="4"  response="0000000100000111" foes="1000000100000111" cont="0"/>
        <request index="5"  response="0000001100000110" foes="1000001100000110" cont="0"/>
        <request index="6"  response="0111011100000100" foes="0111011100000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0001000000000000" cont="0"/>
        <request index="8"  response="1000000001000000" foes="1111000001111000" cont="0"/>
        <request index="9"  response="1000000001000110" foes="1111000001100110" cont="1"/>
        <request index="10" response="1000000001000110" foes="1111000001000110" cont="1"/>
        <request index="11" response="0000000000000010" foes="0000000000000010" cont="0"/>
        <request index="12" response="0000011110000110" foes="0000011111000110" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011101000110" cont="0"/>
        <request index="14" response="0000011100000110" foes="0000011101000110" cont="0"/>
        <request index="15" response="0000011100111110" foes="0000011100111110" cont="1"/>
    </junction>

    <junction id=":12_9_0" type="internal" x="324.62" y="232.34" incLanes=":12_2_0 104_0 104_1" intLanes=":12_4_0 :12_5_0 :12_6_0 :12_7_0"/>
    <junction id=":12_10_0" type="internal" x="321.27" y="224.36" incLanes=":12_8_0 103_0" intLanes=":12_0_0 :12_1_0 :12_4_0 :12_5_0"/>
    <junction id=":13_4_0" type="internal" x="434.64" y="243.74" incLanes=":13_2_0 16_0" intLanes=":13_3_0"/>
    <junction id=":19_7_0" type="internal" x="381.96" y="369.60" incLanes=":19_2_0 24_0" intLanes=":19_4_0 :19_5_0 :19_6_0"/>
    <junction id=":23_6_0" type="internal" x="524.97" y="711.00" incLanes=":23_5_0 67_0 67_1" intLanes=":23_0_0 :23_1_0"/>
    <junction id=":27_14_0" type="internal" x="1564.91" y="573.33" incLanes=":27_2_0 46_0 46_1" intLanes=":27_4_0 :27_4_1 :27_4_2 :27_7_0 :27_8_0 :27_9_0 :27_11_0 :27_11_1 :27_13_0"/>
    <junction id=":27_15_0" type="internal" x="1555.26" y="572.78" incLanes=":27_7_0 34_0 34_1" intLanes=":27_1_0 :27_2_0 :27_9_0 :27_10_0 :27_11_0 :27_11_1"/>
    <junction id=":27_16_0" type="internal" x="1552.38" y="576.10" incLanes=":27_10_0 31_0 31_1" intLanes=":27_0_0 :27_1_0 :27_4_0 :27_4_1 :27_4_2 :27_7_0 :27_11_0 :27_11_1 :27_13_0"/>
    <junction id=":27_17_0" type="internal" x="1561.56" y="580.25" incLanes=":27_13_0 43[1]_0 43[1]_1 43[1]_2" intLanes=":27_1_0 :27_2_0 :27_3_0 :27_4_0 :27_4_1 :27_4_2 :27_9_0 :27_10_0"/>
    <junction id=":30_6_0" type="internal" x="568.18" y="260.69" incLanes=":30_2_0 218_0" intLanes=":30_0_0 :30_3_0 :30_4_0"/>
    <junction id=":30_7_0" type="internal" x="573.36" y="258.98" incLanes=":30_5_0 44_0" intLanes=":30_0_0 :30_1_0 :30_3_0"/>
    <junction id=":31_5_0" type="internal" x="743.90" y="222.82" incLanes=":31_4_0 42_0" intLanes=":31_0_0 :31_1_0"/>
    <junction id=":34_9_0" type="internal" x="1583.25" y="473.52" incLanes=":34_3_0 113_0 113_1 113_2" intLanes=":34_5_0 :34_6_0 :34_6_1 :34_6_2"/>
    <junction id=":46_6_0" type="internal" x="1334.47" y="400.59" incLanes=":46_2_0 58[1]_0" intLanes=":46_3_0 :46_4_0"/>
    <junction id=":46_7_0" type="internal" x="1328.46" y="396.78" incLanes=":46_5_0 65_0" intLanes=":46_0_0 :46_1_0"/>
    <junction id=":48_4_0" type="internal" x="1109.36" y="333.01" incLanes=":48_1_0 61_0" intLanes=":48_2_0 :48_3_0"/>
    <junction id=":50_4_0" type="internal" x="1018.75" y="135.01" incLanes=":50_2_0 62_0" intLanes=":50_0_0 :50_3_0"/>
    <junction id=":51_9_0" type="internal" x="1435.75" y="430.27" incLanes=":51_6_0 118_0" intLanes=":51_0_0 :51_1_0 :51_3_0 :51_4_0 :51_8_0"/>
    <junction id=":57_5_0" type="internal" x="647.15" y="996.34" incLanes=":57_1_0 137_0" intLanes=":57_3_0 :57_4_0"/>
    <junction id=":6_4_0" type="internal" x="285.25" y="137.58" incLanes=":6_0_0 8_0" intLanes=":6_2_0 :6_3_0"/>
    <junction id=":61_5_0" type="internal" x="937.41" y="637.59" incLanes=":61_1_0 87[1][1]_0" intLanes=":61_3_0 :61_4_0"/>
    <junction id=":61_6_0" type="internal" x="938.03" y="637.58" incLanes=":61_2_0 87[1][1]_0" intLanes=":61_4_0"/>
    <junction id=":62_6_0" type="internal" x="970.64" y="643.35" incLanes=":62_2_0 m90_0" intLanes=":62_3_0"/>
    <junction id=":62_7_0" type="internal" x="964.54" y="641.39" incLanes=":62_4_0 90_0" intLanes=":62_0_0 :62_1_0"/>
    <junction id=":62_8_0" type="internal" x="963.63" y="641.39" incLanes=":62_5_0 90_0" intLanes=":62_1_0"/>
    <junction id=":78_11_0" type="internal" x="1423.06" y="1083.97" incLanes=":78_10_0 124_0 124_1 125_0 125_1 203[0]_0" intLanes=":78_0_0 :78_4_0 :78_4_1 :78_6_0 :78_6_1"/>
    <junction id=":81_7_0" type="internal" x="848.02" y="920.19" incLanes=":81_6_0 224[1]_0" intLanes=":81_1_0 :81_2_0 :81_3_0"/>
    <junction id=":82_4_0" type="internal" x="776.62" y="612.07" incLanes=":82_3_0 187_0" intLanes=":82_0_0 :82_1_0"/>
    <junction id=":86_3_0" type="internal" x="564.60" y="384.16" incLanes=":86_1_0 219_0" intLanes=":86_2_0"/>
    <junction id=":9_16_0" type="internal" x="588.42" y="854.55" incLanes=":9_6_0 85_0 85_1" intLanes=":9_1_0 :9_1_1 :9_8_0 :9_9_0 :9_9_1 :9_11_0 :9_12_0 :9_12_1 :9_12_2"/>
    <junction id=":9_17_0" type="internal" x="583.29" y="850.32" incLanes=":9_9_0 12_0 12_1 12_2" intLanes=":9_0_0 :9_1_0 :9_1_1 :9_4_0 :9_4_1 :9_6_0 :9_12_0 :9_12_1 :9_12_2 :9_15_0"/>
    <junction id=":9_17_1" type="internal" x="577.40" y="837.20" incLanes=":9_9_1 12_0 12_1 12_2" intLanes=":9_0_0 :9_1_0 :9_1_1 :9_4_0 :9_4_1 :9_6_0 :9_12_0 :9_12_1 :9_12_2 :9_15_0"/>
    <junction id=":9_18_0" type="internal" x="585.29" y="858.11" incLanes=":9_15_0 71_0 71_1" intLanes=":9_1_0 :9_1_1 :9_3_0 :9_4_0 :9_4_1 :9_8_0 :9_9_0 :9_9_1"/>

    <connection from="1" to="204a[0]" fromLane="0" toLane="0" via=":1_3_0" tl="221" linkIndex="3" dir="l" state="o"/>
    <connection from="1" to="204a[0]" fromLane="1" toLane="1" via=":1_3_1" tl="221" linkIndex="4" dir="l" state="o"/>
    <connection from="10" to="13" fromLane="0" toLane="0" via=":6_1_0" dir="r" state="m"/>
    <connection from="103" to="49" fromLane="0" toLane="0" via=":12_0_0" tl="273" linkIndex="0" dir="r" state="O"/>
    <connection from="103" to="14" fromLane="0" toLane="0" via=":12_1_0" tl="273" linkIndex="1" dir="s" state="O"/>
    <connection from="103" to="16" fromLane="1" toLane="0" via=":12_2_0" tl="273" linkIndex="2" dir="l" state="o"/>
    <connection from="104" to="16" fromLane="0" toLane="0" via=":12_6_0" tl="273" linkIndex="6" dir="r" state="O"/>
    <connection from="104" to="24" fromLane="1" toLane="0" via=":12_7_0" tl="273" linkIndex="7" dir="s" state="O"/>
    <connection from="104" to="49" fromLane="1" toLane="0" via=":12_8_0" tl="273" linkIndex="8" dir="l" state="o"/>
    <connection from="109[0]" to="109[1][0]+20003" fromLane="0" toLane="0" via=":71_0_0" dir="s" state="M"/>
    <connection from="109[0]" to="109[1][0]+20003" fromLane="0" toLane="1" via=":71_0_1" dir="s" state="M"/>
    <connection from="109[1][0]+20003" to="109[1][1]" fromLane="1" toLane="0" via=":72_0_0" dir="s" state="M"/>
    <connection from="109[1][1]" to="120" fromLane="0" toLane="0" via=":73_2_0" dir="r" state="M"/>
    <connection from="109[1][1]" to="116" fromLane="0" toLane="0" via=":73_3_0" dir="s" state="M"/>
    <connection from="11" to="72[0]" fromLane="0" toLane="0" via=":9_7_0" tl="219" linkIndex="7" dir="r" state="O"/>
    <connection from="11" to="84" fromLane="0" toLane="0" via=":9_8_0" tl="219" linkIndex="8" dir="s" state="O"/>
    <connection from="11" to="86" fromLane="1" toLane="1" via=":9_9_0" tl="219" linkIndex="9" dir="l" state="o"/>
    <connection from="11" to="86" fromLane="2" toLane="2" via=":9_9_1" tl="219" linkIndex="10" dir="l" state="o"/>
    <connection from="110" to="185" fromLane="0" toLane="0" via=":70_0_0" dir="s" state="M"/>
    <connection from="113" to="118" fromLane="0" toLane="0" via=":34_5_0" tl="210" linkIndex="16" dir="r" state="O"/>
    <connection from="113" to="209" fromLane="0" toLane="0" via=":34_6_0" tl="210" linkIndex="17" dir="s" state="O"/>
    <connection from="113" to="209" fromLane="1" toLane="1" via=":34_6_1" tl="210" linkIndex="18" dir="s" state="O"/>
    <connection from="113" to="209" fromLane="2" toLane="2" via=":34_6_2" tl="210" linkIndex="19" dir="s" state="O"/>
    <connection from="114" to="121" fromLane="2" toLane="0" via=":114-end_0_0" dir="t" state="M"/>
    <connection from="115" to="110" fromLane="0" toLane="0" via=":73_0_0" dir="s" state="M"/>
    <connection from="116" to="46" fromLane="0" toLane="0" via=":37_0_0" dir="s" state="M"/>
    <connection from="116" to="46" fromLane="0" toLane="1" via=":37_0_1" dir="s" state="M"/>
    <connection from="116" to="46" fromLane="0" toLane="2" via=":37_0_2" dir="s" state="M"/>
    <connection from="117" to="209" fromLane="0" toLane="0" via=":34_4_0" tl="210" linkIndex="15" dir="r" state="o"/>
    <connection from="118" to="119" fromLane="0" toLane="0" via=":51_0_0" dir="r" state="M"/>
    <connection from="118" to="65" fromLane="0" toLane="0" via=":51_1_0" dir="s" state="M"/>
    <connection from="119" to="116" fromLane="0" toLane="0" via=":73_1_0" dir="r" state="m"/>
    <connection from="12" to="86" fromLane="0" toLane="0" via=":9_0_0" tl="219" linkIndex="0" dir="r" state="O"/>
    <connection from="12" to="67" fromLane="1" toLane="0" via=":9_1_0" tl="219" linkIndex="1" dir="s" state="O"/>
    <connection from="12" to="67" fromLane="2" toLane="1" via=":9_1_1" tl="219" linkIndex="2" dir="s" state="O"/>
    <connection from="120" to="65" fromLane="0" toLane="0" via=":51_7_0" dir="r" state="m"/>
    <connection from="120" to="117" fromLane="0" toLane="0" via=":51_8_0" dir="l" state="m"/>
    <connection from="121" to="203[1]" fromLane="0" toLane="0" via=":78_8_0" tl="235" linkIndex="22" dir="r" state="o"/>
    <connection from="121" to="m2" fromLane="0" toLane="0" via=":78_9_0" tl="235" linkIndex="23" dir="s" state="o"/>
    <connection from="121" to="114" fromLane="0" toLane="2" via=":78_10_0" tl="235" linkIndex="24" dir="t" state="o"/>
    <connection from="122" to="3" fromLane="0" toLane="0" via=":0_0_0" dir="R" state="M"/>
    <connection from="122" to="3" fromLane="1" toLane="1" via=":0_0_1" dir="R" state="M"/>
    <connection from="122" to="1b" fromLane="1" toLane="0" via=":0_2_0" dir="s" state="M"/>
    <connection from="122" to="1b" fromLane="2" toLane="1" via=":0_2_1" dir="s" state="M"/>
    <connection from="124" to="114" fromLane="0" toLane="1" via=":78_6_0" tl="235" linkIndex="20" dir="s" state="o"/>
    <connection from="124" to="114" fromLane="1" toLane="2" via=":78_6_1" tl="235" linkIndex="21" dir="s" state="o"/>
    <connection from="125" to="114" fromLane="0" toLane="0" via=":78_4_0" tl="235" linkIndex="18" dir="s" state="o"/>
    <connection from="125" to="114" fromLane="1" toLane="1" via=":78_4_1" tl="235" linkIndex="19" dir="s" state="o"/>
    <connection from="127" to="77[1][0]" fromLane="0" toLane="0" via=":42_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="127" to="77[1][0]" fromLane="1" toLane="1" via=":42_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="13" to="104" fromLane="0" toLane="0" via=":11_0_0" dir="s" state="M"/>
    <connection from="13" to="104" fromLane="0" toLane="1" via=":11_0_1" dir="s" state="M"/>
    <connection from="131" to="117" fromLane="0" toLane="0" via=":51_2_0" dir="r" state="m"/>
    <connection from="131" to="119" fromLane="0" toLane="0" via=":51_3_0" dir="s" state="m"/>
    <connection from="131" to="65" fromLane="0" toLane="0" via=":51_4_0" dir="l" state="m"/>
    <connection from="133" to="31" fromLane="0" toLane="0" via=":26_0_0" dir="s" state="M"/>
    <connection from="133" to="31" fromLane="0" toLane="1" via=":26_0_1" dir="s" state="M"/>
    <connection from="133" to="31" fromLane="0" toLane="2" via=":26_0_2" dir="s" state="M"/>
    <connection from="134" to="134b" fromLane="0" toLane="0" via=":26_3_0" dir="s" state="M"/>
    <connection from="134b" to="133" fromLane="0" toLane="0" via=":133-begin_0_0" dir="t" state="M"/>
    <connection from="135" to="179" fromLane="0" toLane="0" via=":81_0_0" dir="r" state="m"/>
    <connection from="135" to="181" fromLane="0" toLane="0" via=":81_1_0" dir="s" state="m"/>
    <connection from="136" to="135" fromLane="0" toLane="0" via=":135-begin_0_0" dir="t" state="M"/>
    <connection from="137" to="180" fromLane="0" toLane="0" via=":57_4_0" dir="s" state="M"/>
    <connection from="138" to="137" fromLane="0" toLane="0" via=":137-begin_0_0" dir="t" state="M"/>
    <connection from="14" to="9" fromLane="0" toLane="0" via=":6_0_0" dir="l" state="m"/>
    <connection from="15" to="24" fromLane="0" toLane="0" via=":12_3_0" tl="273" linkIndex="3" dir="r" state="o"/>
    <connection from="15" to="49" fromLane="0" toLane="0" via=":12_4_0" tl="273" linkIndex="4" dir="s" state="o"/>
    <connection from="15" to="14" fromLane="0" toLane="0" via=":12_5_0" tl="273" linkIndex="5" dir="l" state="o"/>
    <connection from="153" to="87[0]" fromLane="0" toLane="0" via=":63_1_0" tl="209" linkIndex="1" dir="r" state="o"/>
    <connection from="159" to="42" fromLane="0" toLane="0" via=":32_2_0" dir="s" state="M"/>
    <connection from="16" to="37" fromLane="0" toLane="0" via=":13_3_0" dir="s" state="M"/>
    <connection from="160" to="61" fromLane="0" toLane="0" via=":50_3_0" dir="l" state="m"/>
    <connection from="161" to="194" fromLane="0" toLane="0" via=":79_0_0" dir="r" state="M"/>
    <connection from="161" to="122" fromLane="0" toLane="0" via=":79_1_0" dir="s" state="M"/>
    <connection from="161" to="122" fromLane="1" toLane="1" via=":79_1_1" dir="s" state="M"/>
    <connection from="161" to="122" fromLane="2" toLane="2" via=":79_1_2" dir="s" state="M"/>
    <connection from="165" to="31" fromLane="0" toLane="0" via=":26_4_0" dir="r" state="m"/>
    <connection from="165" to="31" fromLane="0" toLane="1" via=":26_4_1" dir="r" state="m"/>
    <connection from="165" to="134b" fromLane="0" toLane="0" via=":26_6_0" dir="l" state="m"/>
    <connection from="165" to="166" fromLane="0" toLane="0" via=":26_7_0" dir="t" state="M"/>
    <connection from="17" to="71" fromLane="0" toLane="0" via=":16_0_0" dir="s" state="M"/>
    <connection from="17" to="71" fromLane="1" toLane="1" via=":16_0_1" dir="s" state="M"/>
    <connection from="17" to="71" fromLane="1" toLane="2" via=":16_0_2" dir="s" state="M"/>
    <connection from="171" to="161" fromLane="0" toLane="0" via=":52_0_0" tl="220" linkIndex="7" dir="r" state="o"/>
    <connection from="173" to="62" fromLane="0" toLane="0" via=":48_0_0" dir="s" state="M"/>
    <connection from="173" to="58[0]" fromLane="0" toLane="0" via=":48_1_0" dir="l" state="m"/>
    <connection from="179" to="138" fromLane="0" toLane="0" via=":57_0_0" dir="s" state="M"/>
    <connection from="179" to="83" fromLane="0" toLane="0" via=":57_1_0" dir="l" state="m"/>
    <connection from="18" to="17" fromLane="0" toLane="0" via=":15_0_0" tl="220" linkIndex="0" dir="r" state="O"/>
    <connection from="18" to="17" fromLane="0" toLane="1" via=":15_0_1" tl="220" linkIndex="1" dir="r" state="O"/>
    <connection from="18" to="69" fromLane="1" toLane="1" via=":15_2_0" tl="220" linkIndex="2" dir="l" state="o"/>
    <connection from="180" to="181" fromLane="0" toLane="0" via=":81_5_0" dir="r" state="M"/>
    <connection from="180" to="136" fromLane="0" toLane="0" via=":81_6_0" dir="l" state="m"/>
    <connection from="181" to="18" fromLane="0" toLane="0" via=":17_0_0" dir="s" state="M"/>
    <connection from="181" to="18" fromLane="1" toLane="1" via=":17_0_1" dir="s" state="M"/>
    <connection from="185" to="92" fromLane="0" toLane="0" via=":68_0_0" dir="s" state="M"/>
    <connection from="186" to="109[0]" fromLane="0" toLane="0" via=":70_2_0" dir="s" state="M"/>
    <connection from="187" to="191" fromLane="0" toLane="0" via=":82_0_0" tl="209" linkIndex="3" dir="r" state="O"/>
    <connection from="187" to="190" fromLane="0" toLane="0" via=":82_1_0" tl="209" linkIndex="4" dir="s" state="O"/>
    <connection from="188" to="87[0]" fromLane="0" toLane="0" via=":63_2_0" tl="209" linkIndex="2" dir="s" state="O"/>
    <connection from="189[0]" to="189[1][0]+20000" fromLane="0" toLane="0" via=":84_0_0" dir="s" state="M"/>
    <connection from="189[0]" to="189[1][0]+20000" fromLane="0" toLane="1" via=":84_0_1" dir="s" state="M"/>
    <connection from="189[1][0]+20000" to="189[1][1]" fromLane="1" toLane="0" via=":85_0_0" dir="s" state="M"/>
    <connection from="189[1][1]" to="188" fromLane="0" toLane="0" via=":82_2_0" tl="209" linkIndex="5" dir="s" state="O"/>
    <connection from="189[1][1]" to="191" fromLane="0" toLane="0" via=":82_3_0" tl="209" linkIndex="6" dir="l" state="o"/>
    <connection from="19" to="22" fromLane="0" toLane="0" via=":19_3_0" dir="r" state="m"/>
    <connection from="19" to="103" fromLane="0" toLane="0" via=":19_4_0" dir="l" state="m"/>
    <connection from="190" to="77[0]" fromLane="0" toLane="0" via=":54_0_0" dir="s" state="M"/>
    <connection from="191" to="69" fromLane="0" toLane="0" via=":15_3_0" tl="220" linkIndex="3" dir="r" state="o"/>
    <connection from="191" to="17" fromLane="0" toLane="1" via=":15_4_0" tl="220" linkIndex="4" dir="l" state="o"/>
    <connection from="194" to="91" fromLane="0" toLane="0" via=":66_0_0" dir="l" state="m"/>
    <connection from="195" to="61" fromLane="0" toLane="0" via=":50_1_0" dir="s" state="M"/>
    <connection from="195" to="159" fromLane="0" toLane="0" via=":50_2_0" dir="l" state="m"/>
    <connection from="197" to="109[0]" fromLane="0" toLane="0" via=":70_1_0" dir="r" state="m"/>
    <connection from="1b" to="1" fromLane="0" toLane="0" via=":1b_0_0" tl="221" linkIndex="5" dir="s" state="o"/>
    <connection from="1b" to="1" fromLane="1" toLane="1" via=":1b_0_1" tl="221" linkIndex="6" dir="s" state="o"/>
    <connection from="2" to="202" fromLane="0" toLane="0" via=":3_0_0" tl="221" linkIndex="15" dir="r" state="O"/>
    <connection from="2" to="202" fromLane="1" toLane="1" via=":3_0_1" tl="221" linkIndex="16" dir="r" state="O"/>
    <connection from="2" to="202" fromLane="2" toLane="2" via=":3_0_2" tl="221" linkIndex="17" dir="r" state="O"/>
    <connection from="2" to="4" fromLane="2" toLane="0" via=":3_3_0" tl="221" linkIndex="18" dir="s" state="O"/>
    <connection from="20" to="219" fromLane="0" toLane="0" via=":18_5_0" dir="s" state="M"/>
    <connection from="200" to="60" fromLane="0" toLane="0" via=":49_0_0" dir="s" state="M"/>
    <connection from="20001+87[1][0]" to="87[1][1]" fromLane="1" toLane="0" via=":60_0_0" dir="s" state="M"/>
    <connection from="20002+89[1][0]" to="89[1][1]" fromLane="1" toLane="0" via=":65_0_0" dir="s" state="M"/>
    <connection from="201" to="4c" fromLane="0" toLane="0" via=":1c_0_0" tl="221" linkIndex="10" dir="r" state="O"/>
    <connection from="201" to="201c" fromLane="0" toLane="0" via=":1c_1_0" tl="221" linkIndex="11" dir="s" state="O"/>
    <connection from="201" to="201c" fromLane="1" toLane="1" via=":1c_1_1" tl="221" linkIndex="12" dir="s" state="O"/>
    <connection from="201" to="201c" fromLane="2" toLane="2" via=":1c_1_2" tl="221" linkIndex="13" dir="s" state="O"/>
    <connection from="201c" to="204a[0]" fromLane="0" toLane="0" via=":1_0_0" tl="221" linkIndex="0" dir="s" state="O"/>
    <connection from="201c" to="204a[0]" fromLane="1" toLane="1" via=":1_0_1" tl="221" linkIndex="1" dir="s" state="O"/>
    <connection from="201c" to="204a[0]" fromLane="2" toLane="2" via=":1_0_2" tl="221" linkIndex="2" dir="s" state="O"/>
    <connection from="202" to="34" fromLane="0" toLane="0" via=":29_0_0" dir="s" state="M"/>
    <connection from="202" to="34" fromLane="1" toLane="1" via=":29_0_1" dir="s" state="M"/>
    <connection from="202" to="34" fromLane="2" toLane="2" via=":29_0_2" dir="s" state="M"/>
    <connection from="203[0]" to="114" fromLane="0" toLane="0" via=":78_0_0" tl="235" linkIndex="14" dir="r" state="O"/>
    <connection from="203[0]" to="203[1]" fromLane="0" toLane="0" via=":78_1_0" tl="235" linkIndex="15" dir="L" state="O"/>
    <connection from="203[0]" to="203[1]" fromLane="1" toLane="1" via=":78_1_1" tl="235" linkIndex="16" dir="L" state="O"/>
    <connection from="203[0]" to="203[1]" fromLane="2" toLane="2" via=":78_1_2" tl="235" linkIndex="17" dir="L" state="O"/>
    <connection from="203[1]" to="203[1]b" fromLane="0" toLane="0" via=":1b_2_0" tl="221" linkIndex="7" dir="s" state="O"/>
    <connection from="203[1]" to="203[1]b" fromLane="1" toLane="1" via=":1b_2_1" tl="221" linkIndex="8" dir="s" state="O"/>
    <connection from="203[1]" to="203[1]b" fromLane="2" toLane="2" via=":1b_2_2" tl="221" linkIndex="9" dir="s" state="O"/>
    <connection from="203[1]b" to="202" fromLane="0" toLane="0" via=":3_4_0" tl="221" linkIndex="19" dir="s" state="o"/>
    <connection from="203[1]b" to="202" fromLane="1" toLane="1" via=":3_4_1" tl="221" linkIndex="20" dir="s" state="o"/>
    <connection from="203[1]b" to="202" fromLane="2" toLane="2" via=":3_4_2" tl="221" linkIndex="21" dir="s" state="o"/>
    <connection from="204[1][0]" to="204[1][1]" fromLane="0" toLane="0" via=":44_5_0" tl="235" linkIndex="10" dir="s" state="o"/>
    <connection from="204[1][0]" to="204[1][1]" fromLane="0" toLane="1" via=":44_5_1" tl="235" linkIndex="11" dir="s" state="o"/>
    <connection from="204[1][0]" to="204[1][1]" fromLane="1" toLane="2" via=":44_5_2" tl="235" linkIndex="12" dir="s" state="o"/>
    <connection from="204[1][0]" to="125" fromLane="1" toLane="0" via=":44_8_0" tl="235" linkIndex="13" dir="l" state="o"/>
    <connection from="204a[0]" to="204b[0]" fromLane="0" toLane="0" via=":204c_0_0" tl="235" linkIndex="0" dir="s" state="O"/>
    <connection from="204a[0]" to="204b[0]" fromLane="0" toLane="1" via=":204c_0_1" tl="235" linkIndex="1" dir="s" state="O"/>
    <connection from="204a[0]" to="204b[0]" fromLane="1" toLane="2" via=":204c_0_2" tl="235" linkIndex="2" dir="s" state="O"/>
    <connection from="204a[0]" to="124" fromLane="1" toLane="0" via=":204c_3_0" tl="235" linkIndex="3" dir="l" state="O"/>
    <connection from="204a[0]" to="124" fromLane="2" toLane="1" via=":204c_3_1" tl="235" linkIndex="4" dir="l" state="O"/>
    <connection from="204b[0]" to="54" fromLane="0" toLane="0" via=":43_0_0" dir="r" state="M"/>
    <connection from="204b[0]" to="54" fromLane="0" toLane="1" via=":43_0_1" dir="r" state="M"/>
    <connection from="204b[0]" to="204[1][0]" fromLane="1" toLane="0" via=":43_2_0" dir="s" state="M"/>
    <connection from="204b[0]" to="204[1][0]" fromLane="2" toLane="1" via=":43_2_1" dir="s" state="M"/>
    <connection from="206" to="30" fromLane="0" toLane="0" via=":25_0_0" dir="r" state="M"/>
    <connection from="206" to="32" fromLane="0" toLane="0" via=":25_1_0" dir="l" state="M"/>
    <connection from="210" to="43[0]" fromLane="0" toLane="0" via=":33_0_0" dir="s" state="M"/>
    <connection from="210" to="43[0]" fromLane="1" toLane="1" via=":33_0_1" dir="s" state="M"/>
    <connection from="210" to="43[0]" fromLane="2" toLane="2" via=":33_0_2" dir="s" state="M"/>
    <connection from="211" to="45" fromLane="0" toLane="0" via=":36_0_0" dir="l" state="M"/>
    <connection from="212" to="10" fromLane="0" toLane="0" via=":7_2_0" dir="s" state="M"/>
    <connection from="218" to="38" fromLane="0" toLane="0" via=":30_4_0" dir="r" state="M"/>
    <connection from="218" to="36" fromLane="0" toLane="0" via=":30_5_0" dir="l" state="m"/>
    <connection from="219" to="218" fromLane="0" toLane="0" via=":86_2_0" dir="r" state="M"/>
    <connection from="21a" to="21b" fromLane="0" toLane="0" via=":21m_0_0" dir="s" state="M"/>
    <connection from="21b" to="103" fromLane="0" toLane="0" via=":19_0_0" dir="s" state="M"/>
    <connection from="21b" to="103" fromLane="0" toLane="1" via=":19_0_1" dir="s" state="M"/>
    <connection from="21b" to="20" fromLane="0" toLane="0" via=":19_2_0" dir="l" state="m"/>
    <connection from="22" to="59" fromLane="0" toLane="0" via=":21_0_0" dir="s" state="M"/>
    <connection from="22" to="59" fromLane="0" toLane="1" via=":21_0_1" dir="s" state="M"/>
    <connection from="220" to="19" fromLane="0" toLane="0" via=":18_2_0" dir="s" state="M"/>
    <connection from="220b" to="220" fromLane="0" toLane="0" via=":86_0_0" dir="s" state="M"/>
    <connection from="220b" to="218" fromLane="0" toLane="0" via=":86_1_0" dir="l" state="m"/>
    <connection from="224[0]" to="224[1]" fromLane="0" toLane="0" via=":87_0_0" dir="s" state="M"/>
    <connection from="224[0]" to="222" fromLane="0" toLane="0" via=":87_1_0" dir="s" state="M"/>
    <connection from="224[1]" to="136" fromLane="0" toLane="0" via=":81_2_0" dir="r" state="M"/>
    <connection from="224[1]" to="179" fromLane="0" toLane="0" via=":81_3_0" dir="s" state="M"/>
    <connection from="224[1]" to="181" fromLane="0" toLane="1" via=":81_4_0" dir="l" state="M"/>
    <connection from="24" to="20" fromLane="0" toLane="0" via=":19_5_0" dir="r" state="M"/>
    <connection from="24" to="22" fromLane="0" toLane="0" via=":19_6_0" dir="s" state="M"/>
    <connection from="3" to="2" fromLane="0" toLane="0" via=":2_0_0" dir="s" state="M"/>
    <connection from="3" to="2" fromLane="1" toLane="1" via=":2_0_1" dir="s" state="M"/>
    <connection from="3" to="2" fromLane="1" toLane="2" via=":2_0_2" dir="s" state="M"/>
    <connection from="31" to="201" fromLane="0" toLane="0" via=":27_0_0" tl="210" linkIndex="0" dir="r" state="o"/>
    <connection from="31" to="115" fromLane="1" toLane="0" via=":27_1_0" tl="210" linkIndex="1" dir="s" state="o"/>
    <connection from="31" to="113" fromLane="2" toLane="2" via=":27_2_0" tl="210" linkIndex="2" dir="l" state="o"/>
    <connection from="32" to="40" fromLane="0" toLane="0" via=":28_1_0" dir="r" state="m"/>
    <connection from="32" to="35" fromLane="0" toLane="0" via=":28_2_0" dir="l" state="m"/>
    <connection from="33" to="10" fromLane="0" toLane="0" via=":7_0_0" dir="r" state="m"/>
    <connection from="33" to="211" fromLane="0" toLane="0" via=":7_1_0" dir="l" state="m"/>
    <connection from="34" to="113" fromLane="0" toLane="0" via=":27_11_0" tl="210" linkIndex="11" dir="s" state="O"/>
    <connection from="34" to="113" fromLane="1" toLane="1" via=":27_11_1" tl="210" linkIndex="12" dir="s" state="O"/>
    <connection from="34" to="134" fromLane="2" toLane="0" via=":27_13_0" tl="210" linkIndex="13" dir="l" state="o"/>
    <connection from="35" to="38" fromLane="0" toLane="0" via=":30_0_0" dir="s" state="m"/>
    <connection from="36" to="40" fromLane="0" toLane="0" via=":28_3_0" dir="s" state="M"/>
    <connection from="37" to="36" fromLane="0" toLane="0" via=":30_3_0" dir="s" state="m"/>
    <connection from="38" to="50" fromLane="0" toLane="0" via=":13_0_0" dir="r" state="M"/>
    <connection from="38" to="15" fromLane="0" toLane="0" via=":13_1_0" dir="s" state="M"/>
    <connection from="38" to="33" fromLane="0" toLane="0" via=":13_2_0" dir="l" state="m"/>
    <connection from="39" to="35" fromLane="0" toLane="0" via=":28_0_0" dir="s" state="M"/>
    <connection from="4" to="4c" fromLane="0" toLane="0" via=":1c_4_0" tl="221" linkIndex="14" dir="s" state="o"/>
    <connection from="40" to="93" fromLane="0" toLane="0" via=":31_2_0" dir="r" state="M"/>
    <connection from="40" to="41" fromLane="0" toLane="0" via=":31_3_0" dir="s" state="M"/>
    <connection from="40" to="153" fromLane="0" toLane="0" via=":31_4_0" dir="l" state="m"/>
    <connection from="41" to="160" fromLane="0" toLane="0" via=":32_5_0" dir="s" state="M"/>
    <connection from="42" to="153" fromLane="0" toLane="0" via=":31_0_0" dir="r" state="M"/>
    <connection from="42" to="39" fromLane="0" toLane="0" via=":31_1_0" dir="s" state="M"/>
    <connection from="43[0]" to="43[1]" fromLane="0" toLane="0" uncontrolled="1" via=":34_0_0" dir="s" state="M"/>
    <connection from="43[0]" to="43[1]" fromLane="1" toLane="1" uncontrolled="1" via=":34_0_1" dir="s" state="M"/>
    <connection from="43[0]" to="43[1]" fromLane="1" toLane="2" uncontrolled="1" via=":34_0_2" dir="s" state="M"/>
    <connection from="43[0]" to="118" fromLane="2" toLane="0" via=":34_3_0" tl="210" linkIndex="14" dir="l" state="o"/>
    <connection from="43[1]" to="134" fromLane="0" toLane="0" via=":27_3_0" tl="210" linkIndex="3" dir="r" state="O"/>
    <connection from="43[1]" to="201" fromLane="0" toLane="0" via=":27_4_0" tl="210" linkIndex="4" dir="s" state="O"/>
    <connection from="43[1]" to="201" fromLane="1" toLane="1" via=":27_4_1" tl="210" linkIndex="5" dir="s" state="O"/>
    <connection from="43[1]" to="201" fromLane="2" toLane="2" via=":27_4_2" tl="210" linkIndex="6" dir="s" state="O"/>
    <connection from="43[1]" to="115" fromLane="2" toLane="0" via=":27_7_0" tl="210" linkIndex="7" dir="l" state="o"/>
    <connection from="44" to="36" fromLane="0" toLane="0" via=":30_1_0" dir="r" state="M"/>
    <connection from="44" to="38" fromLane="0" toLane="0" via=":30_2_0" dir="l" state="m"/>
    <connection from="45" to="206" fromLane="0" toLane="0" via=":35_0_0" dir="r" state="M"/>
    <connection from="45" to="44" fromLane="0" toLane="0" via=":35_1_0" dir="s" state="M"/>
    <connection from="46" to="113" fromLane="0" toLane="0" via=":27_8_0" tl="210" linkIndex="8" dir="r" state="o"/>
    <connection from="46" to="134" fromLane="1" toLane="0" via=":27_9_0" tl="210" linkIndex="9" dir="s" state="o"/>
    <connection from="46" to="201" fromLane="2" toLane="0" via=":27_10_0" tl="210" linkIndex="10" dir="l" state="o"/>
    <connection from="48" to="160" fromLane="0" toLane="0" via=":32_3_0" dir="r" state="m"/>
    <connection from="48" to="42" fromLane="0" toLane="0" via=":32_4_0" dir="l" state="m"/>
    <connection from="50" to="219" fromLane="0" toLane="0" via=":18_3_0" dir="r" state="m"/>
    <connection from="50" to="19" fromLane="0" toLane="0" via=":18_4_0" dir="l" state="m"/>
    <connection from="51" to="19" fromLane="0" toLane="0" via=":18_0_0" dir="r" state="m"/>
    <connection from="51" to="219" fromLane="0" toLane="0" via=":18_1_0" dir="l" state="m"/>
    <connection from="53[0]" to="78[1][1]" fromLane="0" toLane="0" via=":40_1_0" dir="r" state="M"/>
    <connection from="53[0]" to="53[1][0]" fromLane="0" toLane="0" via=":40_2_0" dir="s" state="M"/>
    <connection from="53[0]" to="53[1][0]" fromLane="1" toLane="1" via=":40_2_1" dir="s" state="M"/>
    <connection from="53[1][0]" to="79" fromLane="0" toLane="0" via=":41_0_0" dir="R" state="M"/>
    <connection from="53[1][0]" to="53[1][1][0]" fromLane="0" toLane="0" via=":41_1_0" dir="s" state="M"/>
    <connection from="53[1][0]" to="53[1][1][0]" fromLane="1" toLane="1" via=":41_1_1" dir="s" state="M"/>
    <connection from="53[1][1][0]" to="77[1][0]" fromLane="0" toLane="0" via=":42_2_0" dir="s" state="M"/>
    <connection from="53[1][1][0]" to="77[1][0]" fromLane="1" toLane="1" via=":42_2_1" dir="s" state="M"/>
    <connection from="53cd" to="82" fromLane="0" toLane="0" via=":39_0_0" dir="r" state="M"/>
    <connection from="53cd" to="53[0]" fromLane="0" toLane="0" via=":39_1_0" dir="s" state="M"/>
    <connection from="53cd" to="53[0]" fromLane="1" toLane="1" via=":39_1_1" dir="s" state="M"/>
    <connection from="55" to="55b" fromLane="0" toLane="0" via=":55m_0_0" dir="s" state="M"/>
    <connection from="55" to="55b" fromLane="0" toLane="1" via=":55m_0_1" dir="s" state="M"/>
    <connection from="55" to="55b" fromLane="0" toLane="2" via=":55m_0_2" dir="s" state="M"/>
    <connection from="55b" to="204[1][1]" fromLane="0" toLane="0" via=":44_0_0" tl="235" linkIndex="5" dir="r" state="O"/>
    <connection from="55b" to="204[1][1]" fromLane="0" toLane="1" via=":44_0_1" tl="235" linkIndex="6" dir="r" state="O"/>
    <connection from="55b" to="204[1][1]" fromLane="0" toLane="2" via=":44_0_2" tl="235" linkIndex="7" dir="r" state="O"/>
    <connection from="55b" to="125" fromLane="1" toLane="0" via=":44_3_0" tl="235" linkIndex="8" dir="s" state="O"/>
    <connection from="55b" to="125" fromLane="2" toLane="1" via=":44_3_1" tl="235" linkIndex="9" dir="s" state="O"/>
    <connection from="56a" to="m1" fromLane="0" toLane="0" via=":56m_0_0" dir="r" state="M"/>
    <connection from="56a" to="56b" fromLane="0" toLane="0" via=":56m_1_0" dir="s" state="M"/>
    <connection from="56a" to="56b" fromLane="1" toLane="1" via=":56m_1_1" dir="s" state="M"/>
    <connection from="56b" to="77bc" fromLane="0" toLane="0" via=":20b_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="56b" to="77bc" fromLane="1" toLane="1" via=":20b_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="57[0]" to="57[1]" fromLane="0" toLane="0" via=":47_0_0" dir="s" state="M"/>
    <connection from="57[1]" to="62" fromLane="0" toLane="0" via=":48_2_0" dir="l" state="m"/>
    <connection from="58[0]" to="58[1]" fromLane="0" toLane="0" via=":47_1_0" dir="r" state="M"/>
    <connection from="58[1]" to="200" fromLane="0" toLane="0" via=":46_3_0" dir="r" state="M"/>
    <connection from="58[1]" to="66" fromLane="0" toLane="0" via=":46_4_0" dir="s" state="M"/>
    <connection from="58[1]" to="197" fromLane="0" toLane="0" via=":46_5_0" dir="l" state="m"/>
    <connection from="59" to="53cd" fromLane="0" toLane="0" via=":39a_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="59" to="53cd" fromLane="1" toLane="1" via=":39a_0_1" dir="s" state="m" visibility="9.00"/>
    <connection from="61" to="58[0]" fromLane="0" toLane="0" via=":48_3_0" dir="r" state="M"/>
    <connection from="62" to="159" fromLane="0" toLane="0" via=":50_0_0" dir="r" state="M"/>
    <connection from="65" to="197" fromLane="0" toLane="0" via=":46_0_0" dir="r" state="M"/>
    <connection from="65" to="57[0]" fromLane="0" toLane="0" via=":46_1_0" dir="s" state="M"/>
    <connection from="65" to="200" fromLane="0" toLane="0" via=":46_2_0" dir="l" state="m"/>
    <connection from="66" to="117" fromLane="0" toLane="0" via=":51_5_0" dir="s" state="M"/>
    <connection from="66" to="119" fromLane="0" toLane="0" via=":51_6_0" dir="l" state="m"/>
    <connection from="67" to="26" fromLane="0" toLane="0" keepClear="0" via=":23_0_0" dir="r" state="M"/>
    <connection from="67" to="80" fromLane="1" toLane="0" keepClear="0" via=":23_1_0" dir="s" state="M"/>
    <connection from="68" to="11" fromLane="0" toLane="0" via=":8_0_0" dir="s" state="M"/>
    <connection from="68" to="11" fromLane="0" toLane="1" via=":8_0_1" dir="s" state="M"/>
    <connection from="68" to="11" fromLane="1" toLane="2" via=":8_0_2" dir="s" state="M"/>
    <connection from="69" to="161" fromLane="0" toLane="0" via=":52_1_0" tl="220" linkIndex="8" dir="s" state="O"/>
    <connection from="69" to="161" fromLane="1" toLane="1" via=":52_1_1" tl="220" linkIndex="9" dir="s" state="O"/>
    <connection from="69" to="161" fromLane="1" toLane="2" via=":52_1_2" tl="220" linkIndex="10" dir="s" state="O"/>
    <connection from="71" to="84" fromLane="0" toLane="0" via=":9_3_0" tl="219" linkIndex="3" dir="r" state="o"/>
    <connection from="71" to="86" fromLane="0" toLane="0" via=":9_4_0" tl="219" linkIndex="4" dir="s" state="o"/>
    <connection from="71" to="86" fromLane="1" toLane="1" via=":9_4_1" tl="219" linkIndex="5" dir="s" state="o"/>
    <connection from="71" to="67" fromLane="2" toLane="1" via=":9_6_0" tl="219" linkIndex="6" dir="l" state="o"/>
    <connection from="72[0]" to="72[1]" fromLane="1" toLane="0" via=":53_1_0" tl="220" linkIndex="11" dir="s" state="O"/>
    <connection from="72[0]" to="72[1]" fromLane="2" toLane="1" via=":53_1_1" tl="220" linkIndex="12" dir="s" state="O"/>
    <connection from="72[1]" to="69" fromLane="0" toLane="0" via=":15_5_0" tl="220" linkIndex="5" dir="s" state="O"/>
    <connection from="72[1]" to="69" fromLane="1" toLane="1" via=":15_5_1" tl="220" linkIndex="6" dir="s" state="O"/>
    <connection from="74" to="72[1]" fromLane="0" toLane="0" uncontrolled="1" via=":53_0_0" dir="r" state="m"/>
    <connection from="75" to="51" fromLane="0" toLane="0" via=":38_0_0" dir="s" state="m"/>
    <connection from="77[0]" to="53[1][0]" fromLane="0" toLane="0" via=":40_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="77[1][0]" to="77[1][1]" fromLane="0" toLane="0" via=":20a_0_0" dir="r" state="M"/>
    <connection from="77[1][0]" to="77ab" fromLane="0" toLane="0" via=":20a_1_0" dir="s" state="M"/>
    <connection from="77[1][0]" to="77ab" fromLane="1" toLane="1" via=":20a_1_1" dir="s" state="M"/>
    <connection from="77ab" to="77bc" fromLane="0" toLane="0" via=":20b_2_0" dir="s" state="M"/>
    <connection from="77ab" to="77bc" fromLane="1" toLane="1" via=":20b_2_1" dir="s" state="M"/>
    <connection from="77bc" to="21a" fromLane="0" toLane="0" via=":20c_0_0" dir="r" state="M"/>
    <connection from="77bc" to="77cd" fromLane="0" toLane="0" via=":20c_1_0" dir="s" state="M"/>
    <connection from="77bc" to="77cd" fromLane="1" toLane="1" via=":20c_1_1" dir="s" state="M"/>
    <connection from="77cd" to="53cd" fromLane="0" toLane="0" via=":39a_2_0" dir="s" state="M"/>
    <connection from="77cd" to="53cd" fromLane="1" toLane="1" via=":39a_2_1" dir="s" state="M"/>
    <connection from="78[0]" to="56a" fromLane="0" toLane="0" via=":45_0_0" dir="s" state="M"/>
    <connection from="78[0]" to="56a" fromLane="0" toLane="1" via=":45_0_1" dir="s" state="M"/>
    <connection from="78[1][1]" to="75" fromLane="0" toLane="0" via=":54_1_0" dir="r" state="M"/>
    <connection from="78[1][1]" to="189[0]" fromLane="0" toLane="0" via=":54_2_0" dir="s" state="M"/>
    <connection from="79" to="74" fromLane="0" toLane="0" keepClear="0" via=":23_2_0" dir="r" state="M"/>
    <connection from="79" to="68" fromLane="0" toLane="0" keepClear="0" via=":23_3_0" dir="s" state="M"/>
    <connection from="79" to="68" fromLane="0" toLane="1" keepClear="0" via=":23_3_1" dir="s" state="M"/>
    <connection from="79" to="26" fromLane="0" toLane="0" keepClear="0" via=":23_5_0" dir="l" state="m"/>
    <connection from="8" to="9" fromLane="0" toLane="0" via=":6_2_0" dir="r" state="M"/>
    <connection from="8" to="13" fromLane="0" toLane="0" via=":6_3_0" dir="s" state="M"/>
    <connection from="80" to="127" fromLane="0" toLane="0" via=":56_0_0" dir="s" state="M"/>
    <connection from="80" to="127" fromLane="0" toLane="1" via=":56_0_1" dir="s" state="M"/>
    <connection from="82" to="51" fromLane="0" toLane="0" via=":38_1_0" dir="r" state="M"/>
    <connection from="83" to="12" fromLane="0" toLane="0" via=":10_0_0" dir="s" state="M"/>
    <connection from="83" to="12" fromLane="0" toLane="1" via=":10_0_1" dir="s" state="M"/>
    <connection from="83" to="12" fromLane="0" toLane="2" via=":10_0_2" dir="s" state="M"/>
    <connection from="84" to="180" fromLane="0" toLane="0" via=":57_2_0" dir="r" state="m"/>
    <connection from="84" to="138" fromLane="0" toLane="0" via=":57_3_0" dir="l" state="m"/>
    <connection from="85" to="67" fromLane="0" toLane="0" via=":9_11_0" tl="219" linkIndex="11" dir="r" state="o"/>
    <connection from="85" to="72[0]" fromLane="0" toLane="0" via=":9_12_0" tl="219" linkIndex="12" dir="s" state="o"/>
    <connection from="85" to="72[0]" fromLane="1" toLane="1" via=":9_12_1" tl="219" linkIndex="13" dir="s" state="o"/>
    <connection from="85" to="72[0]" fromLane="1" toLane="2" via=":9_12_2" tl="219" linkIndex="14" dir="s" state="o"/>
    <connection from="85" to="84" fromLane="2" toLane="0" via=":9_15_0" tl="219" linkIndex="15" dir="l" state="o"/>
    <connection from="87[0]" to="20001+87[1][0]" fromLane="0" toLane="0" via=":59_0_0" dir="s" state="M"/>
    <connection from="87[0]" to="20001+87[1][0]" fromLane="0" toLane="1" via=":59_0_1" dir="s" state="M"/>
    <connection from="87[1][1]" to="97" fromLane="0" toLane="0" via=":61_3_0" dir="r" state="M"/>
    <connection from="87[1][1]" to="m90" fromLane="0" toLane="0" via=":61_4_0" dir="s" state="M"/>
    <connection from="88" to="187" fromLane="0" toLane="0" via=":63_0_0" tl="209" linkIndex="0" dir="s" state="O"/>
    <connection from="89[0]" to="20002+89[1][0]" fromLane="0" toLane="0" via=":64_0_0" dir="s" state="M"/>
    <connection from="89[0]" to="20002+89[1][0]" fromLane="0" toLane="1" via=":64_0_1" dir="s" state="M"/>
    <connection from="89[1][1]" to="91" fromLane="0" toLane="0" via=":66_2_0" dir="s" state="M"/>
    <connection from="9" to="211" fromLane="0" toLane="0" via=":7_3_0" dir="s" state="M"/>
    <connection from="90" to="171" fromLane="0" toLane="0" via=":62_0_0" dir="r" state="M"/>
    <connection from="90" to="m91" fromLane="0" toLane="0" via=":62_1_0" dir="s" state="M"/>
    <connection from="90" to="89[0]" fromLane="0" toLane="0" via=":62_2_0" dir="t" state="m"/>
    <connection from="91" to="173" fromLane="0" toLane="0" via=":68_1_0" dir="r" state="M"/>
    <connection from="91" to="186" fromLane="0" toLane="0" via=":68_2_0" dir="s" state="M"/>
    <connection from="92" to="90" fromLane="0" toLane="0" via=":66_1_0" dir="s" state="M"/>
    <connection from="93" to="28" fromLane="0" toLane="0" via=":24_0_0" dir="s" state="M"/>
    <connection from="93" to="48" fromLane="0" toLane="0" via=":24_1_0" dir="l" state="M"/>
    <connection from="97" to="42" fromLane="0" toLane="0" via=":32_0_0" dir="r" state="m"/>
    <connection from="97" to="160" fromLane="0" toLane="0" via=":32_1_0" dir="l" state="m"/>
    <connection from="m1" to="21b" fromLane="0" toLane="0" via=":21m_1_0" dir="r" state="m"/>
    <connection from="m2" to="54" fromLane="0" toLane="0" via=":43_4_0" dir="s" state="m"/>
    <connection from="m90" to="89[0]" fromLane="0" toLane="0" via=":62_3_0" dir="s" state="M"/>
    <connection from="m90" to="171" fromLane="0" toLane="0" via=":62_4_0" dir="l" state="m"/>
    <connection from="m90" to="m91" fromLane="0" toLane="0" via=":62_5_0" dir="t" state="m"/>
    <connection from="m91" to="88" fromLane="0" toLane="0" via=":61_0_0" dir="s" state="M"/>
    <connection from="m91" to="97" fromLane="0" toLane="0" via=":61_1_0" dir="l" state="m"/>
    <connection from="m91" to="m90" fromLane="0" toLane="0" via=":61_2_0" dir="t" state="m"/>

    <connection from=":0_0" to="3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":0_0" to="3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":0_2" to="1b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_2" to="1b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_0" to="204a[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_0" to="204a[0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_0" to="204a[0]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1_3" to="204a[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_3" to="204a[0]" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":10_0" to="12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_0" to="12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":10_0" to="12" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":11_0" to="104" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_0" to="104" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":114-end_0" to="121" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":12_0" to="49" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_1" to="14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_2" to="16" fromLane="0" toLane="0" via=":12_9_0" dir="l" state="m"/>
    <connection from=":12_9" to="16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_3" to="24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_4" to="49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_5" to="14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_6" to="16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_7" to="24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_8" to="49" fromLane="0" toLane="0" via=":12_10_0" dir="l" state="m"/>
    <connection from=":12_10" to="49" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_0" to="50" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_1" to="15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_2" to="33" fromLane="0" toLane="0" via=":13_4_0" dir="l" state="m"/>
    <connection from=":13_4" to="33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_3" to="37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":133-begin_0" to="133" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":135-begin_0" to="135" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":137-begin_0" to="137" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":15_0" to="17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_0" to="17" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":15_2" to="69" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":15_3" to="69" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_4" to="17" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":15_5" to="69" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_5" to="69" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":16_0" to="71" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_0" to="71" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":16_0" to="71" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":17_0" to="18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_0" to="18" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":18_0" to="19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_1" to="219" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_2" to="19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_3" to="219" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_4" to="19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_5" to="219" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_0" to="103" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_0" to="103" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":19_2" to="20" fromLane="0" toLane="0" via=":19_7_0" dir="l" state="m"/>
    <connection from=":19_7" to="20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_3" to="22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_4" to="103" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_5" to="20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_6" to="22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1b_0" to="1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1b_0" to="1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1b_2" to="203[1]b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1b_2" to="203[1]b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1b_2" to="203[1]b" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1c_0" to="4c" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1c_1" to="201c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1c_1" to="201c" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1c_1" to="201c" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1c_4" to="4c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_0" to="2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_0" to="2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_0" to="2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":204c_0" to="204b[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204c_0" to="204b[0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":204c_0" to="204b[0]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":204c_3" to="124" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":204c_3" to="124" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":20a_0" to="77[1][1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20a_1" to="77ab" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20a_1" to="77ab" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":20b_0" to="77bc" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20b_0" to="77bc" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":20b_2" to="77bc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20b_2" to="77bc" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":20c_0" to="21a" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":20c_1" to="77cd" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20c_1" to="77cd" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":21_0" to="59" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_0" to="59" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":21m_0" to="21b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21m_1" to="21b" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23_0" to="26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23_1" to="80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_2" to="74" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23_3" to="68" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_3" to="68" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":23_5" to="26" fromLane="0" toLane="0" via=":23_6_0" dir="l" state="m"/>
    <connection from=":23_6" to="26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":24_0" to="28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_1" to="48" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25_0" to="30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25_1" to="32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26_0" to="31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_0" to="31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":26_0" to="31" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":26_3" to="134b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_4" to="31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26_4" to="31" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":26_6" to="134b" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26_7" to="166" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":27_0" to="201" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":27_1" to="115" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_2" to="113" fromLane="0" toLane="2" via=":27_14_0" dir="l" state="m"/>
    <connection from=":27_14" to="113" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":27_3" to="134" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":27_4" to="201" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_4" to="201" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":27_4" to="201" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":27_7" to="115" fromLane="0" toLane="0" via=":27_15_0" dir="l" state="m"/>
    <connection from=":27_15" to="115" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":27_8" to="113" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":27_9" to="134" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_10" to="201" fromLane="0" toLane="0" via=":27_16_0" dir="l" state="m"/>
    <connection from=":27_16" to="201" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":27_11" to="113" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_11" to="113" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":27_13" to="134" fromLane="0" toLane="0" via=":27_17_0" dir="l" state="m"/>
    <connection from=":27_17" to="134" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":28_0" to="35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28_1" to="40" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":28_2" to="35" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":28_3" to="40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_0" to="34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_0" to="34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":29_0" to="34" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":3_0" to="202" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_0" to="202" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":3_0" to="202" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":3_3" to="4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_4" to="202" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_4" to="202" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3_4" to="202" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":30_0" to="38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_1" to="36" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":30_2" to="38" fromLane="0" toLane="0" via=":30_6_0" dir="l" state="m"/>
    <connection from=":30_6" to="38" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":30_3" to="36" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_4" to="38" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":30_5" to="36" fromLane="0" toLane="0" via=":30_7_0" dir="l" state="m"/>
    <connection from=":30_7" to="36" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":31_0" to="153" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":31_1" to="39" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_2" to="93" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":31_3" to="41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_4" to="153" fromLane="0" toLane="0" via=":31_5_0" dir="l" state="m"/>
    <connection from=":31_5" to="153" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":32_0" to="42" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":32_1" to="160" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":32_2" to="42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":32_3" to="160" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":32_4" to="42" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":32_5" to="160" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_0" to="43[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_0" to="43[0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":33_0" to="43[0]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":34_0" to="43[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_0" to="43[1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":34_0" to="43[1]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":34_3" to="118" fromLane="0" toLane="0" via=":34_9_0" dir="l" state="m"/>
    <connection from=":34_9" to="118" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":34_4" to="209" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":34_5" to="118" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":34_6" to="209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_6" to="209" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":34_6" to="209" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":35_0" to="206" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":35_1" to="44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_0" to="45" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":37_0" to="46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":37_0" to="46" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":37_0" to="46" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":38_0" to="51" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38_1" to="51" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":39_0" to="82" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":39_1" to="53[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_1" to="53[0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":39a_0" to="53cd" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39a_0" to="53cd" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":39a_2" to="53cd" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39a_2" to="53cd" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":40_0" to="53[1][0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":40_1" to="78[1][1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":40_2" to="53[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_2" to="53[1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":41_0" to="79" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":41_1" to="53[1][1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":41_1" to="53[1][1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":42_0" to="77[1][0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":42_0" to="77[1][0]" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":42_2" to="77[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":42_2" to="77[1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":43_0" to="54" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":43_0" to="54" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":43_2" to="204[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43_2" to="204[1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":43_4" to="54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_0" to="204[1][1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":44_0" to="204[1][1]" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":44_0" to="204[1][1]" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":44_3" to="125" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_3" to="125" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":44_5" to="204[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_5" to="204[1][1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":44_5" to="204[1][1]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":44_8" to="125" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":45_0" to="56a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_0" to="56a" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":46_0" to="197" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":46_1" to="57[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":46_2" to="200" fromLane="0" toLane="0" via=":46_6_0" dir="l" state="m"/>
    <connection from=":46_6" to="200" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":46_3" to="200" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":46_4" to="66" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":46_5" to="197" fromLane="0" toLane="0" via=":46_7_0" dir="l" state="m"/>
    <connection from=":46_7" to="197" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":47_0" to="57[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_1" to="58[1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":48_0" to="62" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":48_1" to="58[0]" fromLane="0" toLane="0" via=":48_4_0" dir="l" state="m"/>
    <connection from=":48_4" to="58[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":48_2" to="62" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":48_3" to="58[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":49_0" to="60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":50_0" to="159" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":50_1" to="61" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":50_2" to="159" fromLane="0" toLane="0" via=":50_4_0" dir="l" state="m"/>
    <connection from=":50_4" to="159" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":50_3" to="61" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":51_0" to="119" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":51_1" to="65" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_2" to="117" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":51_3" to="119" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_4" to="65" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":51_5" to="117" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_6" to="119" fromLane="0" toLane="0" via=":51_9_0" dir="l" state="m"/>
    <connection from=":51_9" to="119" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":51_7" to="65" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":51_8" to="117" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":52_0" to="161" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":52_1" to="161" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":52_1" to="161" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":52_1" to="161" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":53_0" to="72[1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":53_1" to="72[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_1" to="72[1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":54_0" to="77[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_1" to="75" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":54_2" to="189[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55m_0" to="55b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55m_0" to="55b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":55m_0" to="55b" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":56_0" to="127" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":56_0" to="127" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":56m_0" to="m1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":56m_1" to="56b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":56m_1" to="56b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":57_0" to="138" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_1" to="83" fromLane="0" toLane="0" via=":57_5_0" dir="l" state="m"/>
    <connection from=":57_5" to="83" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":57_2" to="180" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":57_3" to="138" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":57_4" to="180" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59_0" to="20001+87[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59_0" to="20001+87[1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_0" to="9" fromLane="0" toLane="0" via=":6_4_0" dir="l" state="m"/>
    <connection from=":6_4" to="9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_1" to="13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_2" to="9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_3" to="13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":60_0" to="87[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_0" to="88" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_1" to="97" fromLane="0" toLane="0" via=":61_5_0" dir="l" state="m"/>
    <connection from=":61_5" to="97" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":61_2" to="m90" fromLane="0" toLane="0" via=":61_6_0" dir="t" state="m"/>
    <connection from=":61_6" to="m90" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":61_3" to="97" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":61_4" to="m90" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62_0" to="171" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":62_1" to="m91" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62_2" to="89[0]" fromLane="0" toLane="0" via=":62_6_0" dir="t" state="m"/>
    <connection from=":62_6" to="89[0]" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":62_3" to="89[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62_4" to="171" fromLane="0" toLane="0" via=":62_7_0" dir="l" state="m"/>
    <connection from=":62_7" to="171" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":62_5" to="m91" fromLane="0" toLane="0" via=":62_8_0" dir="t" state="m"/>
    <connection from=":62_8" to="m91" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":63_0" to="187" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_1" to="87[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":63_2" to="87[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":64_0" to="20002+89[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":64_0" to="20002+89[1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":65_0" to="89[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":66_0" to="91" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":66_1" to="90" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":66_2" to="91" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":68_0" to="92" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":68_1" to="173" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":68_2" to="186" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_0" to="10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_1" to="211" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7_2" to="10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_3" to="211" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_0" to="185" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_1" to="109[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":70_2" to="109[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":71_0" to="109[1][0]+20003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":71_0" to="109[1][0]+20003" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":72_0" to="109[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":73_0" to="110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":73_1" to="116" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":73_2" to="120" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":73_3" to="116" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":78_0" to="114" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":78_1" to="203[1]" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":78_1" to="203[1]" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":78_1" to="203[1]" fromLane="2" toLane="2" dir="L" state="M"/>
    <connection from=":78_4" to="114" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":78_4" to="114" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":78_6" to="114" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":78_6" to="114" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":78_8" to="203[1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":78_9" to="m2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":78_10" to="114" fromLane="0" toLane="2" via=":78_11_0" dir="t" state="m"/>
    <connection from=":78_11" to="114" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":79_0" to="194" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":79_1" to="122" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":79_1" to="122" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":79_1" to="122" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":8_0" to="11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_0" to="11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8_0" to="11" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":81_0" to="179" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":81_1" to="181" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_2" to="136" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":81_3" to="179" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_4" to="181" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":81_5" to="181" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":81_6" to="136" fromLane="0" toLane="0" via=":81_7_0" dir="l" state="m"/>
    <connection from=":81_7" to="136" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":82_0" to="191" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":82_1" to="190" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_2" to="188" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_3" to="191" fromLane="0" toLane="0" via=":82_4_0" dir="l" state="m"/>
    <connection from=":82_4" to="191" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":84_0" to="189[1][0]+20000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_0" to="189[1][0]+20000" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":85_0" to="189[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":86_0" to="220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":86_1" to="218" fromLane="0" toLane="0" via=":86_3_0" dir="l" state="m"/>
    <connection from=":86_3" to="218" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":86_2" to="218" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":87_0" to="224[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_1" to="222" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_0" to="86" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_1" to="67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_1" to="67" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9_3" to="84" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_4" to="86" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_4" to="86" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9_6" to="67" fromLane="0" toLane="1" via=":9_16_0" dir="l" state="m"/>
    <connection from=":9_16" to="67" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_7" to="72[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_8" to="84" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_9" to="86" fromLane="0" toLane="1" via=":9_17_0" dir="l" state="m"/>
    <connection from=":9_17" to="86" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_9" to="86" fromLane="1" toLane="2" via=":9_17_1" dir="l" state="m"/>
    <connection from=":9_17" to="86" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":9_11" to="67" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_12" to="72[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_12" to="72[0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9_12" to="72[0]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":9_15" to="84" fromLane="0" toLane="0" via=":9_18_0" dir="l" state="m"/>
    <connection from=":9_18" to="84" fromLane="0" toLane="0" dir="l" state="M"/>

    <prohibition prohibitor="21a->21b" prohibited="m1->21b"/>
    <prohibition prohibitor="43[1]->201" prohibited="34->134"/>
    <prohibition prohibitor="77cd->53cd" prohibited="59->53cd"/>
    <prohibition prohibitor="53[1][1][0]->77[1][0]" prohibited="127->77[1][0]"/>
    <prohibition prohibitor="186->109[0]" prohibited="197->109[0]"/>
    <prohibition prohibitor="109[1][1]->116" prohibited="119->116"/>
    <roundabout nodes="20a 20b 20c 39 39a 40 41 42" edges="53[0] 53[1][0] 53[1][1][0] 53cd 77[1][0] 77ab 77bc 77cd"/>

</net>
