<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T19:19:35.200231+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="6"/>
        <spider.circle-number value="3"/>
        <spider.space-radius value="110"/>
    </spider_network>

    <output>
        <output-file value="gen-spider.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="13.89"/>
        <default.junctions.type value="traffic_light"/>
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

    <location netOffset="330.00,285.79" convBoundary="0.00,0.00,660.00,571.58" origBoundary="-330.00,-285.79,330.00,285.79" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="334.12,296.12 332.06,293.45 330.00,292.56 328.69,293.12"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="334.12,296.12 331.28,292.30 327.82,289.57 323.72,287.94 322.99,287.85"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="13.89" length="22.01" shape="334.12,296.12 323.11,277.06"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="12.50" length="5.63" shape="334.12,296.12 331.88,290.96"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="334.12,296.12 332.07,291.17"/>
    </edge>
    <edge id=":A1_30" function="internal">
        <lane id=":A1_30_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="328.69,293.12 327.94,293.45 325.88,296.12"/>
    </edge>
    <edge id=":A1_31" function="internal">
        <lane id=":A1_31_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="322.99,287.85 318.99,287.39"/>
    </edge>
    <edge id=":A1_32" function="internal">
        <lane id=":A1_32_0" index="0" disallow="pedestrian" speed="12.50" length="16.07" shape="331.88,290.96 331.14,285.79 331.88,280.62 334.12,275.46"/>
    </edge>
    <edge id=":A1_33" function="internal">
        <lane id=":A1_33_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="332.07,291.17 331.96,290.90 332.40,287.17 335.41,284.94 341.01,284.19"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="341.01,287.39 337.66,287.84 335.86,289.17 335.70,290.59"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="341.01,287.39 336.28,287.94 332.18,289.57 328.72,292.30 328.28,292.89"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="13.89" length="22.01" shape="341.01,287.39 318.99,287.39"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian" speed="12.50" length="5.63" shape="341.01,287.39 335.41,286.74"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="341.01,287.39 335.69,286.68"/>
    </edge>
    <edge id=":A1_34" function="internal">
        <lane id=":A1_34_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="335.70,290.59 335.60,291.40 336.89,294.52"/>
    </edge>
    <edge id=":A1_35" function="internal">
        <lane id=":A1_35_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="328.28,292.89 325.88,296.12"/>
    </edge>
    <edge id=":A1_36" function="internal">
        <lane id=":A1_36_0" index="0" disallow="pedestrian" speed="12.50" length="16.07" shape="335.41,286.74 330.57,284.81 326.47,281.58 323.11,277.06"/>
    </edge>
    <edge id=":A1_37" function="internal">
        <lane id=":A1_37_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="335.69,286.68 335.41,286.64 332.40,284.41 331.96,280.68 334.12,275.46"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="336.89,277.06 335.60,280.18 335.86,282.41 337.01,283.26"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="336.89,277.06 335.00,281.42 334.37,285.79 335.00,290.16 335.29,290.83"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" disallow="pedestrian" speed="13.89" length="22.01" shape="336.89,277.06 325.88,296.12"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" disallow="pedestrian" speed="12.50" length="5.63" shape="336.89,277.06 333.53,281.58"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="336.89,277.06 333.62,281.31"/>
    </edge>
    <edge id=":A1_38" function="internal">
        <lane id=":A1_38_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="337.01,283.26 337.66,283.74 341.01,284.19"/>
    </edge>
    <edge id=":A1_39" function="internal">
        <lane id=":A1_39_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="335.29,290.83 336.89,294.52"/>
    </edge>
    <edge id=":A1_40" function="internal">
        <lane id=":A1_40_0" index="0" disallow="pedestrian" speed="12.50" length="16.07" shape="333.53,281.58 329.43,284.81 324.59,286.74 318.99,287.39"/>
    </edge>
    <edge id=":A1_41" function="internal">
        <lane id=":A1_41_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="333.62,281.31 333.44,281.53 330.00,283.02 326.56,281.53 323.11,277.06"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="325.88,275.46 327.94,278.13 330.00,279.02 331.31,278.46"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="325.88,275.46 328.72,279.28 332.18,282.01 336.28,283.64 337.01,283.73"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" disallow="pedestrian" speed="13.89" length="22.01" shape="325.88,275.46 336.89,294.52"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" disallow="pedestrian" speed="12.50" length="5.63" shape="325.88,275.46 328.12,280.62"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="325.88,275.46 327.93,280.41"/>
    </edge>
    <edge id=":A1_42" function="internal">
        <lane id=":A1_42_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="331.31,278.46 332.06,278.13 334.12,275.46"/>
    </edge>
    <edge id=":A1_43" function="internal">
        <lane id=":A1_43_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="337.01,283.73 341.01,284.19"/>
    </edge>
    <edge id=":A1_44" function="internal">
        <lane id=":A1_44_0" index="0" disallow="pedestrian" speed="12.50" length="16.07" shape="328.12,280.62 328.86,285.79 328.12,290.96 325.88,296.12"/>
    </edge>
    <edge id=":A1_45" function="internal">
        <lane id=":A1_45_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="327.93,280.41 328.04,280.68 327.60,284.41 324.59,286.64 318.99,287.39"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="318.99,284.19 322.34,283.74 324.14,282.41 324.30,280.99"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="318.99,284.19 323.72,283.64 327.82,282.01 331.28,279.28 331.72,278.69"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" disallow="pedestrian" speed="13.89" length="22.01" shape="318.99,284.19 341.01,284.19"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" disallow="pedestrian" speed="12.50" length="5.63" shape="318.99,284.19 324.59,284.84"/>
    </edge>
    <edge id=":A1_24" function="internal">
        <lane id=":A1_24_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="318.99,284.19 324.31,284.90"/>
    </edge>
    <edge id=":A1_46" function="internal">
        <lane id=":A1_46_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="324.30,280.99 324.40,280.18 323.11,277.06"/>
    </edge>
    <edge id=":A1_47" function="internal">
        <lane id=":A1_47_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="331.72,278.69 334.12,275.46"/>
    </edge>
    <edge id=":A1_48" function="internal">
        <lane id=":A1_48_0" index="0" disallow="pedestrian" speed="12.50" length="16.07" shape="324.59,284.84 329.43,286.77 333.53,290.00 336.89,294.52"/>
    </edge>
    <edge id=":A1_49" function="internal">
        <lane id=":A1_49_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="324.31,284.90 324.59,284.94 327.60,287.17 328.04,290.90 325.88,296.12"/>
    </edge>
    <edge id=":A1_25" function="internal">
        <lane id=":A1_25_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="323.11,294.52 324.40,291.40 324.14,289.17 322.99,288.32"/>
    </edge>
    <edge id=":A1_26" function="internal">
        <lane id=":A1_26_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="323.11,294.52 325.00,290.16 325.63,285.79 325.00,281.42 324.71,280.75"/>
    </edge>
    <edge id=":A1_27" function="internal">
        <lane id=":A1_27_0" index="0" disallow="pedestrian" speed="13.89" length="22.01" shape="323.11,294.52 334.12,275.46"/>
    </edge>
    <edge id=":A1_28" function="internal">
        <lane id=":A1_28_0" index="0" disallow="pedestrian" speed="12.50" length="5.63" shape="323.11,294.52 326.47,290.00"/>
    </edge>
    <edge id=":A1_29" function="internal">
        <lane id=":A1_29_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="323.11,294.52 326.38,290.27"/>
    </edge>
    <edge id=":A1_50" function="internal">
        <lane id=":A1_50_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="322.99,288.32 322.34,287.84 318.99,287.39"/>
    </edge>
    <edge id=":A1_51" function="internal">
        <lane id=":A1_51_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="324.71,280.75 323.11,277.06"/>
    </edge>
    <edge id=":A1_52" function="internal">
        <lane id=":A1_52_0" index="0" disallow="pedestrian" speed="12.50" length="16.07" shape="326.47,290.00 330.57,286.77 335.41,284.84 341.01,284.19"/>
    </edge>
    <edge id=":A1_53" function="internal">
        <lane id=":A1_53_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="326.38,290.27 326.56,290.05 330.00,288.56 333.44,290.05 336.89,294.52"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1B2 B2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="337.27,291.99 331.73,295.19" outlineShape="338.27,293.72 332.73,296.92 331.82,295.61 330.91,294.82 330.00,294.56 329.10,294.81 330.73,293.46 336.27,290.26 338.26,289.53 337.59,290.17 337.36,291.09 337.59,292.28"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="339.01,282.59 339.01,288.99" outlineShape="341.01,282.59 341.01,288.99 339.41,289.12 338.27,289.52 337.59,290.17 337.37,291.08 337.01,288.99 337.01,282.59 337.37,280.50 337.59,281.41 338.27,282.06 339.41,282.46"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1B6 B6A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="331.73,276.39 337.27,279.59" outlineShape="332.73,274.66 338.27,277.86 338.36,277.91 337.59,279.30 337.36,280.49 337.59,281.41 338.26,282.05 336.27,281.32 330.73,278.12 329.10,276.77 330.00,277.02 330.91,276.76 331.82,275.97"/>
    </edge>
    <edge id=":A1_c3" function="crossing" crossingEdges="A1B5 B5A1">
        <lane id=":A1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="322.73,279.59 328.27,276.39" outlineShape="321.73,277.86 327.27,274.66 328.18,275.97 329.09,276.76 330.00,277.02 330.90,276.77 329.27,278.12 323.73,281.32 321.74,282.05 322.41,281.41 322.64,280.49 322.41,279.30"/>
    </edge>
    <edge id=":A1_c4" function="crossing" crossingEdges="A1B4 B4A1">
        <lane id=":A1_c4_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="320.99,288.99 320.99,282.59" outlineShape="318.99,288.99 318.99,282.59 320.59,282.46 321.73,282.06 322.41,281.41 322.63,280.50 322.99,282.59 322.99,288.99 322.63,291.08 322.41,290.17 321.73,289.52 320.59,289.12"/>
    </edge>
    <edge id=":A1_c5" function="crossing" crossingEdges="A1B3 B3A1">
        <lane id=":A1_c5_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="328.27,295.19 322.73,291.99" outlineShape="327.27,296.92 321.73,293.72 322.41,292.28 322.64,291.09 322.41,290.17 321.74,289.53 323.73,290.26 329.27,293.46 330.90,294.81 330.00,294.56 329.09,294.82 328.18,295.61"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="327.27,296.92 329.00,297.92 331.00,297.92 332.73,296.92 331.82,295.61 330.91,294.82 330.00,294.56 329.09,294.82 328.18,295.61"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="338.27,293.72 340.01,292.72 341.01,290.99 341.01,288.99 339.41,289.12 338.27,289.52 337.59,290.17 337.36,291.09 337.59,292.28"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="341.01,282.59 341.01,280.59 340.01,278.86 338.27,277.86 337.59,279.30 337.36,280.49 337.59,281.41 338.27,282.06 339.41,282.46"/>
    </edge>
    <edge id=":A1_w3" function="walkingarea">
        <lane id=":A1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="332.73,274.66 331.00,273.66 329.00,273.66 327.27,274.66 328.18,275.97 329.09,276.76 330.00,277.02 330.91,276.76 331.82,275.97"/>
    </edge>
    <edge id=":A1_w4" function="walkingarea">
        <lane id=":A1_w4_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="321.73,277.86 319.99,278.86 318.99,280.59 318.99,282.59 320.59,282.46 321.73,282.06 322.41,281.41 322.64,280.49 322.41,279.30"/>
    </edge>
    <edge id=":A1_w5" function="walkingarea">
        <lane id=":A1_w5_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="318.99,288.99 318.99,290.99 319.99,292.72 321.73,293.72 322.41,292.28 322.64,291.09 322.41,290.17 321.73,289.52 320.59,289.12"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="9.79" length="9.06" shape="445.00,287.39 442.90,287.94 440.68,289.57 438.34,292.30 438.05,292.76"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="445.00,287.39 428.99,287.39"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="10.92" length="3.03" shape="445.00,287.39 442.04,286.74"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="9.79" length="4.00" shape="438.05,292.76 435.88,296.12"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="10.92" length="13.35" shape="442.04,286.74 439.07,284.81 436.09,281.58 433.11,277.06"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="9.79" length="8.54" shape="435.88,275.46 438.34,279.28 440.68,282.01 441.00,282.24"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="435.88,275.46 438.12,280.62 438.86,285.79 438.12,290.96 437.48,292.43"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="435.88,275.46 438.04,280.68 437.80,282.70"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" disallow="pedestrian" speed="9.79" length="4.53" shape="441.00,282.24 442.90,283.64 445.00,284.19"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="437.48,292.43 435.88,296.12"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="437.80,282.70 437.60,284.41 434.59,286.64 428.99,287.39"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="428.99,284.19 432.34,283.74 434.14,282.41 434.30,280.99"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="428.99,284.19 445.00,284.19"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="428.99,284.19 434.31,284.90"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="434.30,280.99 434.40,280.18 433.11,277.06"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="434.31,284.90 434.59,284.94 437.60,287.17 438.04,290.90 435.88,296.12"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="433.11,294.52 434.40,291.40 434.14,289.17 432.99,288.32"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="433.11,294.52 435.00,290.16 435.63,285.79 435.00,281.42 434.71,280.75"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="10.92" length="3.99" shape="433.11,294.52 435.31,291.19"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="432.99,288.32 432.34,287.84 428.99,287.39"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="434.71,280.75 433.11,277.06"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" disallow="pedestrian" speed="10.92" length="12.39" shape="435.31,291.19 436.09,290.00 439.07,286.77 442.04,284.84 445.00,284.19"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="443.00,282.59 443.00,288.99" outlineShape="445.00,282.59 445.00,288.99 443.91,289.21 442.74,289.87 441.49,290.97 441.00,291.54 441.00,280.04 441.49,280.61 442.74,281.71 443.91,282.37"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1B6 B6B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="432.73,279.59 438.27,276.39" outlineShape="431.73,277.86 437.27,274.66 438.75,277.08 439.43,278.03 439.27,278.12 433.73,281.32 431.74,282.05 432.41,281.41 432.64,280.49 432.41,279.30"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="430.99,288.99 430.99,282.59" outlineShape="428.99,288.99 428.99,282.59 430.59,282.46 431.73,282.06 432.41,281.41 432.63,280.50 432.99,282.59 432.99,288.99 432.63,291.08 432.41,290.17 431.73,289.52 430.59,289.12"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="438.27,295.19 432.73,291.99" outlineShape="437.27,296.92 431.73,293.72 432.41,292.28 432.64,291.09 432.41,290.17 431.74,289.53 433.73,290.26 439.27,293.46 439.43,293.55 438.75,294.50"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="437.27,296.92 439.00,297.92 445.00,290.99 445.00,288.99 443.91,289.21 442.74,289.87 441.49,290.97 440.16,292.52 438.75,294.50"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="445.00,282.59 445.00,280.59 439.00,273.66 437.27,274.66 438.75,277.08 440.16,279.06 441.49,280.61 442.74,281.71 443.91,282.37"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="431.73,277.86 429.99,278.86 428.99,280.59 428.99,282.59 430.59,282.46 431.73,282.06 432.41,281.41 432.64,280.49 432.41,279.30"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="428.99,288.99 428.99,290.99 429.99,292.72 431.73,293.72 432.41,292.28 432.64,291.09 432.41,290.17 431.73,289.52 430.59,289.12"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="9.79" length="9.06" shape="386.12,386.18 384.59,384.64 382.07,383.53 378.53,382.87 377.99,382.84"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="386.12,386.18 378.11,372.32"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian" speed="10.92" length="3.03" shape="386.12,386.18 385.19,383.29"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="9.79" length="4.00" shape="377.99,382.84 373.99,382.65"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian" speed="10.92" length="13.35" shape="385.19,383.29 385.38,379.75 386.69,375.56 389.12,370.72"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="9.79" length="8.54" shape="391.89,372.32 389.81,376.36 388.62,379.75 388.57,380.14"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="391.89,372.32 388.53,376.84 384.43,380.07 379.59,382.00 377.99,382.19"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="391.89,372.32 388.44,376.79 386.58,377.60"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" disallow="pedestrian" speed="9.79" length="4.53" shape="388.57,380.14 388.31,382.49 388.89,384.58"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="377.99,382.19 373.99,382.65"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="386.58,377.60 385.00,378.28 381.56,376.79 378.11,372.32"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="380.88,370.72 382.94,373.39 385.00,374.28 386.31,373.72"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="380.88,370.72 388.89,384.58"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="380.88,370.72 382.93,375.67"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="386.31,373.72 387.06,373.39 389.12,370.72"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="382.93,375.67 383.04,375.94 382.60,379.67 379.59,381.90 373.99,382.65"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="373.99,379.45 377.34,379.00 379.14,377.67 379.30,376.25"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="373.99,379.45 378.72,378.90 382.82,377.27 386.28,374.54 386.72,373.95"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="10.92" length="3.99" shape="373.99,379.45 377.98,379.69"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="379.30,376.25 379.40,375.44 378.11,372.32"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="386.72,373.95 389.12,370.72"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" disallow="pedestrian" speed="10.92" length="12.39" shape="377.98,379.69 379.40,379.77 383.68,380.73 386.84,382.34 388.89,384.58"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="389.27,382.05 383.73,385.25" outlineShape="390.27,383.78 384.64,387.03 383.99,386.15 382.84,385.46 381.26,384.93 380.52,384.79 390.48,379.04 390.23,379.75 389.90,381.38 389.92,382.73"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="386.73,371.65 392.27,374.85" outlineShape="387.73,369.92 393.27,373.12 391.92,375.62 391.43,376.67 391.27,376.58 385.73,373.38 384.10,372.03 385.00,372.28 385.91,372.02 386.82,371.23"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2A1 A1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="377.73,374.85 383.27,371.65" outlineShape="376.73,373.12 382.27,369.92 383.18,371.23 384.09,372.02 385.00,372.28 385.90,372.03 384.27,373.38 378.73,376.58 376.74,377.31 377.41,376.67 377.64,375.75 377.41,374.56"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="375.99,384.25 375.99,377.85" outlineShape="373.99,384.25 373.99,377.85 375.59,377.72 376.73,377.32 377.41,376.67 377.63,375.76 377.99,377.85 377.99,384.25 377.99,384.43 376.84,384.33"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="373.99,384.25 373.99,386.25 383.00,387.98 384.73,386.98 383.99,386.15 382.84,385.46 381.26,384.93 379.26,384.55 376.84,384.33"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="390.27,383.78 392.00,382.78 395.01,374.12 393.27,373.12 391.92,375.62 390.91,377.83 390.23,379.75 389.90,381.38 389.92,382.73"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="387.73,369.92 386.00,368.92 384.00,368.92 382.27,369.92 383.18,371.23 384.09,372.02 385.00,372.28 385.91,372.02 386.82,371.23"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="376.73,373.12 374.99,374.12 373.99,375.85 373.99,377.85 375.59,377.72 376.73,377.32 377.41,376.67 377.64,375.75 377.41,374.56"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="9.79" length="8.54" shape="286.01,382.65 281.47,382.87 277.93,383.53 277.57,383.69"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="286.01,382.65 280.41,382.00 275.57,380.07 271.47,376.84 270.51,375.55"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="286.01,382.65 280.41,381.90 278.78,380.69"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" disallow="pedestrian" speed="9.79" length="4.53" shape="277.57,383.69 275.41,384.64 273.88,386.18"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="270.51,375.55 268.11,372.32"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="278.78,380.69 277.40,379.67 276.96,375.94 279.12,370.72"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="281.89,372.32 280.60,375.44 280.86,377.67 282.01,378.52"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="281.89,372.32 273.88,386.18"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="281.89,372.32 278.62,376.57"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="282.01,378.52 282.66,379.00 286.01,379.45"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="278.62,376.57 278.44,376.79 275.00,378.28 271.56,376.79 268.11,372.32"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="270.88,370.72 272.94,373.39 275.00,374.28 276.31,373.72"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="270.88,370.72 273.72,374.54 277.18,377.27 281.28,378.90 282.01,378.99"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" disallow="pedestrian" speed="10.92" length="3.99" shape="270.88,370.72 272.67,374.29"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="276.31,373.72 277.06,373.39 279.12,370.72"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="282.01,378.99 286.01,379.45"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" disallow="pedestrian" speed="10.92" length="12.39" shape="272.67,374.29 273.31,375.56 274.62,379.75 274.81,383.29 273.88,386.18"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" disallow="pedestrian" speed="9.79" length="9.06" shape="271.11,384.58 271.69,382.49 271.38,379.75 270.19,376.36 269.94,375.88"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="271.11,384.58 279.12,370.72"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" disallow="pedestrian" speed="10.92" length="3.03" shape="271.11,384.58 273.16,382.34"/>
    </edge>
    <edge id=":B3_20" function="internal">
        <lane id=":B3_20_0" index="0" disallow="pedestrian" speed="9.79" length="4.00" shape="269.94,375.88 268.11,372.32"/>
    </edge>
    <edge id=":B3_21" function="internal">
        <lane id=":B3_21_0" index="0" disallow="pedestrian" speed="10.92" length="13.35" shape="273.16,382.34 276.32,380.73 280.60,379.77 286.01,379.45"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="284.01,377.85 284.01,384.25" outlineShape="286.01,377.85 286.01,384.25 283.16,384.33 282.01,384.43 282.01,384.25 282.01,377.85 282.37,375.76 282.59,376.67 283.27,377.32 284.41,377.72"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3A1 A1B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="276.73,371.65 282.27,374.85" outlineShape="277.73,369.92 283.27,373.12 282.59,374.56 282.36,375.75 282.59,376.67 283.26,377.31 281.27,376.58 275.73,373.38 274.10,372.03 275.00,372.28 275.91,372.02 276.82,371.23"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3B4 B4B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="267.73,374.85 273.27,371.65" outlineShape="266.73,373.12 272.27,369.92 273.18,371.23 274.09,372.02 275.00,372.28 275.90,372.03 274.27,373.38 268.73,376.58 268.57,376.67 268.08,375.62"/>
    </edge>
    <edge id=":B3_c3" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="276.27,385.25 270.73,382.05" outlineShape="275.27,386.98 269.73,383.78 270.08,382.73 270.10,381.38 269.77,379.75 269.52,379.04 279.48,384.79 278.74,384.93 277.16,385.46 276.01,386.15"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="275.27,386.98 277.00,387.98 286.01,386.25 286.01,384.25 283.16,384.33 280.74,384.55 278.74,384.93 277.16,385.46 276.01,386.15"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="286.01,377.85 286.01,375.85 285.01,374.12 283.27,373.12 282.59,374.56 282.36,375.75 282.59,376.67 283.27,377.32 284.41,377.72"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="277.73,369.92 276.00,368.92 274.00,368.92 272.27,369.92 273.18,371.23 274.09,372.02 275.00,372.28 275.91,372.02 276.82,371.23"/>
    </edge>
    <edge id=":B3_w3" function="walkingarea">
        <lane id=":B3_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="266.73,373.12 264.99,374.12 268.00,382.78 269.73,383.78 270.08,382.73 270.10,381.38 269.77,379.75 269.09,377.83 268.08,375.62"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" disallow="pedestrian" speed="9.79" length="8.54" shape="224.12,296.12 221.66,292.30 219.32,289.57 219.00,289.34"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="224.12,296.12 221.88,290.96 221.14,285.79 221.88,280.62 222.52,279.15"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="224.12,296.12 221.96,290.90 222.20,288.88"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" disallow="pedestrian" speed="9.79" length="4.53" shape="219.00,289.34 217.10,287.94 215.00,287.39"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="222.52,279.15 224.12,275.46"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="222.20,288.88 222.40,287.17 225.41,284.94 231.01,284.19"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="231.01,287.39 227.66,287.84 225.86,289.17 225.70,290.59"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="231.01,287.39 215.00,287.39"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="231.01,287.39 225.69,286.68"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="225.70,290.59 225.60,291.40 226.89,294.52"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="225.69,286.68 225.41,286.64 222.40,284.41 221.96,280.68 224.12,275.46"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="226.89,277.06 225.60,280.18 225.86,282.41 227.01,283.26"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="226.89,277.06 225.00,281.42 224.37,285.79 225.00,290.16 225.29,290.83"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" disallow="pedestrian" speed="10.92" length="3.99" shape="226.89,277.06 224.69,280.39"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="227.01,283.26 227.66,283.74 231.01,284.19"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="225.29,290.83 226.89,294.52"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" disallow="pedestrian" speed="10.92" length="12.39" shape="224.69,280.39 223.91,281.58 220.93,284.81 217.96,286.74 215.00,287.39"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" disallow="pedestrian" speed="9.79" length="9.06" shape="215.00,284.19 217.10,283.64 219.32,282.01 221.66,279.28 221.95,278.82"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="215.00,284.19 231.01,284.19"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" disallow="pedestrian" speed="10.92" length="3.03" shape="215.00,284.19 217.96,284.84"/>
    </edge>
    <edge id=":B4_20" function="internal">
        <lane id=":B4_20_0" index="0" disallow="pedestrian" speed="9.79" length="4.00" shape="221.95,278.82 224.12,275.46"/>
    </edge>
    <edge id=":B4_21" function="internal">
        <lane id=":B4_21_0" index="0" disallow="pedestrian" speed="10.92" length="13.35" shape="217.96,284.84 220.93,286.77 223.91,290.00 226.89,294.52"/>
    </edge>
    <edge id=":B4_c0" function="crossing" crossingEdges="B4B3 B3B4">
        <lane id=":B4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="227.27,291.99 221.73,295.19" outlineShape="228.27,293.72 222.73,296.92 221.25,294.50 220.57,293.55 220.73,293.46 226.27,290.26 228.26,289.53 227.59,290.17 227.36,291.09 227.59,292.28"/>
    </edge>
    <edge id=":B4_c1" function="crossing" crossingEdges="B4A1 A1B4">
        <lane id=":B4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="229.01,282.59 229.01,288.99" outlineShape="231.01,282.59 231.01,288.99 229.41,289.12 228.27,289.52 227.59,290.17 227.37,291.08 227.01,288.99 227.01,282.59 227.37,280.50 227.59,281.41 228.27,282.06 229.41,282.46"/>
    </edge>
    <edge id=":B4_c2" function="crossing" crossingEdges="B4B5 B5B4">
        <lane id=":B4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="221.73,276.39 227.27,279.59" outlineShape="222.73,274.66 228.27,277.86 228.36,277.91 227.59,279.30 227.36,280.49 227.59,281.41 228.26,282.05 226.27,281.32 220.73,278.12 220.57,278.03 221.25,277.08"/>
    </edge>
    <edge id=":B4_c3" function="crossing" crossingEdges="B4C4 C4B4">
        <lane id=":B4_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="217.00,288.99 217.00,282.59" outlineShape="215.00,288.99 215.00,282.59 216.09,282.37 217.26,281.71 218.51,280.61 219.00,280.04 219.00,291.54 218.51,290.97 217.26,289.87 216.09,289.21"/>
    </edge>
    <edge id=":B4_w0" function="walkingarea">
        <lane id=":B4_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="215.00,288.99 215.00,290.99 221.00,297.92 222.73,296.92 221.25,294.50 219.84,292.52 218.51,290.97 217.26,289.87 216.09,289.21"/>
    </edge>
    <edge id=":B4_w1" function="walkingarea">
        <lane id=":B4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="228.27,293.72 230.01,292.72 231.01,290.99 231.01,288.99 229.41,289.12 228.27,289.52 227.59,290.17 227.36,291.09 227.59,292.28"/>
    </edge>
    <edge id=":B4_w2" function="walkingarea">
        <lane id=":B4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="231.01,282.59 231.01,280.59 230.01,278.86 228.27,277.86 227.59,279.30 227.36,280.49 227.59,281.41 228.27,282.06 229.41,282.46"/>
    </edge>
    <edge id=":B4_w3" function="walkingarea">
        <lane id=":B4_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="222.73,274.66 221.00,273.66 215.00,280.59 215.00,282.59 216.09,282.37 217.26,281.71 218.51,280.61 219.84,279.06 221.25,277.08"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="279.12,200.86 277.06,198.19 275.00,197.30 273.69,197.86"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="279.12,200.86 271.11,187.00"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="279.12,200.86 277.07,195.91"/>
    </edge>
    <edge id=":B5_12" function="internal">
        <lane id=":B5_12_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="273.69,197.86 272.94,198.19 270.88,200.86"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="277.07,195.91 276.96,195.64 277.40,191.91 280.41,189.68 286.01,188.93"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="286.01,192.13 282.66,192.58 280.86,193.91 280.70,195.33"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="286.01,192.13 281.28,192.68 277.18,194.31 273.72,197.04 273.28,197.63"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" disallow="pedestrian" speed="10.92" length="3.99" shape="286.01,192.13 282.02,191.89"/>
    </edge>
    <edge id=":B5_14" function="internal">
        <lane id=":B5_14_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="280.70,195.33 280.60,196.14 281.89,199.26"/>
    </edge>
    <edge id=":B5_15" function="internal">
        <lane id=":B5_15_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="273.28,197.63 270.88,200.86"/>
    </edge>
    <edge id=":B5_16" function="internal">
        <lane id=":B5_16_0" index="0" disallow="pedestrian" speed="10.92" length="12.39" shape="282.02,191.89 280.60,191.81 276.32,190.85 273.16,189.24 271.11,187.00"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" disallow="pedestrian" speed="9.79" length="9.06" shape="273.88,185.40 275.41,186.94 277.93,188.05 281.47,188.71 282.01,188.74"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="273.88,185.40 281.89,199.26"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" disallow="pedestrian" speed="10.92" length="3.03" shape="273.88,185.40 274.81,188.29"/>
    </edge>
    <edge id=":B5_17" function="internal">
        <lane id=":B5_17_0" index="0" disallow="pedestrian" speed="9.79" length="4.00" shape="282.01,188.74 286.01,188.93"/>
    </edge>
    <edge id=":B5_18" function="internal">
        <lane id=":B5_18_0" index="0" disallow="pedestrian" speed="10.92" length="13.35" shape="274.81,188.29 274.62,191.83 273.31,196.02 270.88,200.86"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" disallow="pedestrian" speed="9.79" length="8.54" shape="268.11,199.26 270.19,195.22 271.38,191.83 271.43,191.44"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="268.11,199.26 271.47,194.74 275.57,191.51 280.41,189.58 282.01,189.39"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="268.11,199.26 271.56,194.79 273.42,193.98"/>
    </edge>
    <edge id=":B5_19" function="internal">
        <lane id=":B5_19_0" index="0" disallow="pedestrian" speed="9.79" length="4.53" shape="271.43,191.44 271.69,189.09 271.11,187.00"/>
    </edge>
    <edge id=":B5_20" function="internal">
        <lane id=":B5_20_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="282.01,189.39 286.01,188.93"/>
    </edge>
    <edge id=":B5_21" function="internal">
        <lane id=":B5_21_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="273.42,193.98 275.00,193.30 278.44,194.79 281.89,199.26"/>
    </edge>
    <edge id=":B5_c0" function="crossing" crossingEdges="B5A1 A1B5">
        <lane id=":B5_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="282.27,196.73 276.73,199.93" outlineShape="283.27,198.46 277.73,201.66 276.82,200.35 275.91,199.56 275.00,199.30 274.10,199.55 275.73,198.20 281.27,195.00 283.26,194.27 282.59,194.91 282.36,195.83 282.59,197.02"/>
    </edge>
    <edge id=":B5_c1" function="crossing" crossingEdges="B5B6 B6B5">
        <lane id=":B5_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="284.01,187.33 284.01,193.73" outlineShape="286.01,187.23 286.01,193.83 284.41,193.86 283.27,194.26 282.59,194.91 282.37,195.82 282.01,193.73 282.01,187.33 282.01,187.15 283.16,187.25"/>
    </edge>
    <edge id=":B5_c2" function="crossing" crossingEdges="B5C5 C5B5">
        <lane id=":B5_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="270.73,189.53 276.27,186.33" outlineShape="269.73,187.80 275.27,184.60 275.62,184.40 275.27,184.60 276.01,185.43 277.16,186.12 278.74,186.65 279.48,186.79 269.52,192.54 269.77,191.83 270.10,190.20 270.08,188.85"/>
    </edge>
    <edge id=":B5_c3" function="crossing" crossingEdges="B5B4 B4B5">
        <lane id=":B5_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="273.27,199.93 267.73,196.73" outlineShape="272.27,201.66 266.64,198.41 268.08,195.96 268.57,194.91 268.73,195.00 274.27,198.20 275.90,199.55 275.00,199.30 274.09,199.56 273.18,200.35"/>
    </edge>
    <edge id=":B5_w0" function="walkingarea">
        <lane id=":B5_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="272.27,201.66 274.00,202.66 276.00,202.66 277.73,201.66 276.82,200.35 275.91,199.56 275.00,199.30 274.09,199.56 273.18,200.35"/>
    </edge>
    <edge id=":B5_w1" function="walkingarea">
        <lane id=":B5_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="283.27,198.46 285.01,197.46 286.01,195.73 286.01,193.73 284.41,193.86 283.27,194.26 282.59,194.91 282.36,195.83 282.59,197.02"/>
    </edge>
    <edge id=":B5_w2" function="walkingarea">
        <lane id=":B5_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="286.01,187.33 286.01,185.33 277.00,183.60 275.27,184.60 276.01,185.43 277.16,186.12 278.74,186.65 280.74,187.03 283.16,187.25"/>
    </edge>
    <edge id=":B5_w3" function="walkingarea">
        <lane id=":B5_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="269.73,187.80 268.00,188.80 264.99,197.46 266.73,198.46 268.08,195.96 269.09,193.75 269.77,191.83 270.10,190.20 270.08,188.85"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="389.12,200.86 387.06,198.19 385.00,197.30 383.69,197.86"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="389.12,200.86 386.28,197.04 382.82,194.31 378.72,192.68 377.99,192.59"/>
    </edge>
    <edge id=":B6_2" function="internal">
        <lane id=":B6_2_0" index="0" disallow="pedestrian" speed="10.92" length="3.99" shape="389.12,200.86 387.33,197.29"/>
    </edge>
    <edge id=":B6_12" function="internal">
        <lane id=":B6_12_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="383.69,197.86 382.94,198.19 380.88,200.86"/>
    </edge>
    <edge id=":B6_13" function="internal">
        <lane id=":B6_13_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="377.99,192.59 373.99,192.13"/>
    </edge>
    <edge id=":B6_14" function="internal">
        <lane id=":B6_14_0" index="0" disallow="pedestrian" speed="10.92" length="12.39" shape="387.33,197.29 386.69,196.02 385.38,191.83 385.19,188.29 386.12,185.40"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" disallow="pedestrian" speed="9.79" length="9.06" shape="388.89,187.00 388.31,189.09 388.62,191.83 389.81,195.22 390.06,195.70"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="388.89,187.00 380.88,200.86"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" disallow="pedestrian" speed="10.92" length="3.03" shape="388.89,187.00 386.84,189.24"/>
    </edge>
    <edge id=":B6_15" function="internal">
        <lane id=":B6_15_0" index="0" disallow="pedestrian" speed="9.79" length="4.00" shape="390.06,195.70 391.89,199.26"/>
    </edge>
    <edge id=":B6_16" function="internal">
        <lane id=":B6_16_0" index="0" disallow="pedestrian" speed="10.92" length="13.35" shape="386.84,189.24 383.68,190.85 379.40,191.81 373.99,192.13"/>
    </edge>
    <edge id=":B6_6" function="internal">
        <lane id=":B6_6_0" index="0" disallow="pedestrian" speed="9.79" length="8.54" shape="373.99,188.93 378.53,188.71 382.07,188.05 382.43,187.89"/>
    </edge>
    <edge id=":B6_7" function="internal">
        <lane id=":B6_7_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="373.99,188.93 379.59,189.58 384.43,191.51 388.53,194.74 389.49,196.03"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="373.99,188.93 379.59,189.68 381.22,190.89"/>
    </edge>
    <edge id=":B6_17" function="internal">
        <lane id=":B6_17_0" index="0" disallow="pedestrian" speed="9.79" length="4.53" shape="382.43,187.89 384.59,186.94 386.12,185.40"/>
    </edge>
    <edge id=":B6_18" function="internal">
        <lane id=":B6_18_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="389.49,196.03 391.89,199.26"/>
    </edge>
    <edge id=":B6_19" function="internal">
        <lane id=":B6_19_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="381.22,190.89 382.60,191.91 383.04,195.64 380.88,200.86"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="378.11,199.26 379.40,196.14 379.14,193.91 377.99,193.06"/>
    </edge>
    <edge id=":B6_10" function="internal">
        <lane id=":B6_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="378.11,199.26 386.12,185.40"/>
    </edge>
    <edge id=":B6_11" function="internal">
        <lane id=":B6_11_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="378.11,199.26 381.38,195.02"/>
    </edge>
    <edge id=":B6_20" function="internal">
        <lane id=":B6_20_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="377.99,193.06 377.34,192.58 373.99,192.13"/>
    </edge>
    <edge id=":B6_21" function="internal">
        <lane id=":B6_21_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="381.38,195.02 381.56,194.79 385.00,193.30 388.44,194.79 391.89,199.26"/>
    </edge>
    <edge id=":B6_c0" function="crossing" crossingEdges="B6B1 B1B6">
        <lane id=":B6_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="392.27,196.73 386.73,199.93" outlineShape="393.27,198.46 387.73,201.66 386.82,200.35 385.91,199.56 385.00,199.30 384.10,199.55 385.73,198.20 391.27,195.00 391.43,194.91 391.92,195.96"/>
    </edge>
    <edge id=":B6_c1" function="crossing" crossingEdges="B6C6 C6B6">
        <lane id=":B6_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="383.73,186.33 389.27,189.53" outlineShape="384.73,184.60 390.27,187.80 390.36,187.85 390.27,187.80 389.92,188.85 389.90,190.20 390.23,191.83 390.48,192.54 380.52,186.79 381.26,186.65 382.84,186.12 383.99,185.43"/>
    </edge>
    <edge id=":B6_c2" function="crossing" crossingEdges="B6B5 B5B6">
        <lane id=":B6_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="375.99,193.73 375.99,187.33" outlineShape="373.99,193.83 373.99,187.23 376.84,187.25 377.99,187.15 377.99,187.33 377.99,193.73 377.63,195.82 377.41,194.91 376.73,194.26 375.59,193.86"/>
    </edge>
    <edge id=":B6_c3" function="crossing" crossingEdges="B6A1 A1B6">
        <lane id=":B6_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="383.27,199.93 377.73,196.73" outlineShape="382.27,201.66 376.64,198.41 377.41,197.02 377.64,195.83 377.41,194.91 376.74,194.27 378.73,195.00 384.27,198.20 385.90,199.55 385.00,199.30 384.09,199.56 383.18,200.35"/>
    </edge>
    <edge id=":B6_w0" function="walkingarea">
        <lane id=":B6_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="382.27,201.66 384.00,202.66 386.00,202.66 387.73,201.66 386.82,200.35 385.91,199.56 385.00,199.30 384.09,199.56 383.18,200.35"/>
    </edge>
    <edge id=":B6_w1" function="walkingarea">
        <lane id=":B6_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="393.27,198.46 395.01,197.46 392.00,188.80 390.27,187.80 389.92,188.85 389.90,190.20 390.23,191.83 390.91,193.75 391.92,195.96"/>
    </edge>
    <edge id=":B6_w2" function="walkingarea">
        <lane id=":B6_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="384.73,184.60 383.00,183.60 373.99,185.33 373.99,187.33 376.84,187.25 379.26,187.03 381.26,186.65 382.84,186.12 383.99,185.43"/>
    </edge>
    <edge id=":B6_w3" function="walkingarea">
        <lane id=":B6_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="373.99,193.73 373.99,195.73 374.99,197.46 376.73,198.46 377.41,197.02 377.64,195.83 377.41,194.91 376.73,194.26 375.59,193.86"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="9.79" length="9.06" shape="555.00,287.39 552.90,287.94 550.68,289.57 548.34,292.30 548.05,292.76"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="555.00,287.39 538.99,287.39"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" disallow="pedestrian" speed="10.92" length="3.03" shape="555.00,287.39 552.04,286.74"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="9.79" length="4.00" shape="548.05,292.76 545.88,296.12"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="10.92" length="13.35" shape="552.04,286.74 549.07,284.81 546.09,281.58 543.11,277.06"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="9.79" length="8.54" shape="545.88,275.46 548.34,279.28 550.68,282.01 551.00,282.24"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="545.88,275.46 548.12,280.62 548.86,285.79 548.12,290.96 547.48,292.43"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="545.88,275.46 548.04,280.68 547.80,282.70"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" disallow="pedestrian" speed="9.79" length="4.53" shape="551.00,282.24 552.90,283.64 555.00,284.19"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="547.48,292.43 545.88,296.12"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="547.80,282.70 547.60,284.41 544.59,286.64 538.99,287.39"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="538.99,284.19 542.34,283.74 544.14,282.41 544.30,280.99"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="538.99,284.19 555.00,284.19"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="538.99,284.19 544.31,284.90"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="544.30,280.99 544.40,280.18 543.11,277.06"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="544.31,284.90 544.59,284.94 547.60,287.17 548.04,290.90 545.88,296.12"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="543.11,294.52 544.40,291.40 544.14,289.17 542.99,288.32"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="543.11,294.52 545.00,290.16 545.63,285.79 545.00,281.42 544.71,280.75"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="10.92" length="3.99" shape="543.11,294.52 545.31,291.19"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="542.99,288.32 542.34,287.84 538.99,287.39"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="544.71,280.75 543.11,277.06"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" disallow="pedestrian" speed="10.92" length="12.39" shape="545.31,291.19 546.09,290.00 549.07,286.77 552.04,284.84 555.00,284.19"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="553.00,282.59 553.00,288.99" outlineShape="555.00,282.59 555.00,288.99 553.91,289.21 552.74,289.87 551.49,290.97 551.00,291.54 551.00,280.04 551.49,280.61 552.74,281.71 553.91,282.37"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1C6 C6C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="542.73,279.59 548.27,276.39" outlineShape="541.73,277.86 547.27,274.66 548.76,277.08 549.43,278.03 549.27,278.12 543.73,281.32 541.74,282.05 542.41,281.41 542.64,280.49 542.41,279.30"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="540.99,288.99 540.99,282.59" outlineShape="538.99,288.99 538.99,282.59 540.59,282.46 541.73,282.06 542.41,281.41 542.63,280.50 542.99,282.59 542.99,288.99 542.63,291.08 542.41,290.17 541.73,289.52 540.59,289.12"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="548.27,295.19 542.73,291.99" outlineShape="547.27,296.92 541.73,293.72 541.64,293.67 541.73,293.72 542.41,292.28 542.64,291.09 542.41,290.17 541.74,289.53 543.73,290.26 549.27,293.46 549.43,293.55 548.75,294.50"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="547.27,296.92 549.00,297.92 555.00,290.99 555.00,288.99 553.91,289.21 552.74,289.87 551.49,290.97 550.16,292.52 548.75,294.50"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="555.00,282.59 555.00,280.59 549.00,273.66 547.27,274.66 548.76,277.08 550.16,279.06 551.49,280.61 552.74,281.71 553.91,282.37"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="541.73,277.86 539.99,278.86 538.99,280.59 538.99,282.59 540.59,282.46 541.73,282.06 542.41,281.41 542.64,280.49 542.41,279.30"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="538.99,288.99 538.99,290.99 539.99,292.72 541.73,293.72 542.41,292.28 542.64,291.09 542.41,290.17 541.73,289.52 540.59,289.12"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="9.79" length="9.06" shape="441.12,481.44 439.59,479.90 437.07,478.79 433.53,478.13 432.99,478.10"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="441.12,481.44 433.11,467.58"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" disallow="pedestrian" speed="10.92" length="3.03" shape="441.12,481.44 440.19,478.55"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="9.79" length="4.00" shape="432.99,478.10 428.99,477.91"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian" speed="10.92" length="13.35" shape="440.19,478.55 440.38,475.01 441.69,470.82 444.12,465.98"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="9.79" length="8.54" shape="446.89,467.58 444.81,471.62 443.62,475.01 443.57,475.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="446.89,467.58 443.53,472.10 439.43,475.33 434.59,477.26 432.99,477.45"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="446.89,467.58 443.44,472.05 441.58,472.86"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" disallow="pedestrian" speed="9.79" length="4.53" shape="443.57,475.40 443.31,477.75 443.89,479.84"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="432.99,477.45 428.99,477.91"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="441.58,472.86 440.00,473.54 436.56,472.05 433.11,467.58"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="435.88,465.98 437.94,468.65 440.00,469.54 441.31,468.98"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="435.88,465.98 443.89,479.84"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="435.88,465.98 437.93,470.93"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="441.31,468.98 442.06,468.65 444.12,465.98"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="437.93,470.93 438.04,471.20 437.60,474.93 434.59,477.16 428.99,477.91"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="428.99,474.71 432.34,474.26 434.14,472.93 434.30,471.51"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="428.99,474.71 433.72,474.16 437.82,472.53 441.28,469.80 441.72,469.21"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" disallow="pedestrian" speed="10.92" length="3.99" shape="428.99,474.71 432.98,474.95"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="434.30,471.51 434.40,470.70 433.11,467.58"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="441.72,469.21 444.12,465.98"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" disallow="pedestrian" speed="10.92" length="12.39" shape="432.98,474.95 434.40,475.03 438.68,475.99 441.84,477.60 443.89,479.84"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2D2 D2C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="444.27,477.31 438.73,480.51" outlineShape="445.27,479.04 439.73,482.24 438.99,481.41 437.84,480.72 436.26,480.19 435.52,480.05 445.48,474.30 445.23,475.01 444.90,476.64 444.92,477.99"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="441.73,466.91 447.27,470.11" outlineShape="442.73,465.18 448.27,468.38 448.36,468.43 446.92,470.88 446.43,471.93 446.27,471.84 440.73,468.64 439.10,467.29 440.00,467.54 440.91,467.28 441.82,466.49"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="432.73,470.11 438.27,466.91" outlineShape="431.73,468.38 437.27,465.18 438.18,466.49 439.09,467.28 440.00,467.54 440.90,467.29 439.27,468.64 433.73,471.84 431.74,472.57 432.41,471.93 432.64,471.01 432.41,469.82"/>
    </edge>
    <edge id=":C2_c3" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="430.99,479.51 430.99,473.11" outlineShape="428.99,479.51 428.99,473.11 430.59,472.98 431.73,472.58 432.41,471.93 432.63,471.02 432.99,473.11 432.99,479.51 432.99,479.69 431.84,479.59"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="428.99,479.51 428.99,481.51 438.00,483.24 439.73,482.24 438.99,481.41 437.84,480.72 436.26,480.19 434.26,479.81 431.84,479.59"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="445.27,479.04 447.00,478.04 450.01,469.38 448.27,468.38 446.92,470.88 445.91,473.09 445.23,475.01 444.90,476.64 444.92,477.99"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="442.73,465.18 441.00,464.18 439.00,464.18 437.27,465.18 438.18,466.49 439.09,467.28 440.00,467.54 440.91,467.28 441.82,466.49"/>
    </edge>
    <edge id=":C2_w3" function="walkingarea">
        <lane id=":C2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="431.73,468.38 429.99,469.38 428.99,471.11 428.99,473.11 430.59,472.98 431.73,472.58 432.41,471.93 432.64,471.01 432.41,469.82"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="9.79" length="8.54" shape="231.01,477.91 226.47,478.13 222.93,478.79 222.57,478.95"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="231.01,477.91 225.41,477.26 220.57,475.33 216.47,472.10 215.51,470.81"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="231.01,477.91 225.41,477.16 223.78,475.95"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" disallow="pedestrian" speed="9.79" length="4.53" shape="222.57,478.95 220.41,479.90 218.88,481.44"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="215.51,470.81 213.11,467.58"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="223.78,475.95 222.40,474.93 221.96,471.20 224.12,465.98"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="226.89,467.58 225.60,470.70 225.86,472.93 227.01,473.78"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="226.89,467.58 218.88,481.44"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="226.89,467.58 223.62,471.82"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="227.01,473.78 227.66,474.26 231.01,474.71"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="223.62,471.82 223.44,472.05 220.00,473.54 216.56,472.05 213.11,467.58"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="215.88,465.98 217.94,468.65 220.00,469.54 221.31,468.98"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="215.88,465.98 218.72,469.80 222.18,472.53 226.28,474.16 227.01,474.25"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" disallow="pedestrian" speed="10.92" length="3.99" shape="215.88,465.98 217.67,469.55"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="221.31,468.98 222.06,468.65 224.12,465.98"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="227.01,474.25 231.01,474.71"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" disallow="pedestrian" speed="10.92" length="12.39" shape="217.67,469.55 218.31,470.82 219.62,475.01 219.81,478.55 218.88,481.44"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" disallow="pedestrian" speed="9.79" length="9.06" shape="216.11,479.84 216.69,477.75 216.38,475.01 215.19,471.62 214.94,471.14"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="216.11,479.84 224.12,465.98"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" disallow="pedestrian" speed="10.92" length="3.03" shape="216.11,479.84 218.16,477.60"/>
    </edge>
    <edge id=":C3_20" function="internal">
        <lane id=":C3_20_0" index="0" disallow="pedestrian" speed="9.79" length="4.00" shape="214.94,471.14 213.11,467.58"/>
    </edge>
    <edge id=":C3_21" function="internal">
        <lane id=":C3_21_0" index="0" disallow="pedestrian" speed="10.92" length="13.35" shape="218.16,477.60 221.32,475.99 225.60,475.03 231.01,474.71"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="229.01,473.11 229.01,479.51" outlineShape="231.01,473.11 231.01,479.51 228.16,479.59 227.01,479.69 227.01,479.51 227.01,473.11 227.37,471.02 227.59,471.93 228.27,472.58 229.41,472.98"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3B3 B3C3">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="221.73,466.91 227.27,470.11" outlineShape="222.73,465.18 228.27,468.38 228.36,468.43 227.59,469.82 227.36,471.01 227.59,471.93 228.26,472.57 226.27,471.84 220.73,468.64 219.10,467.29 220.00,467.54 220.91,467.28 221.82,466.49"/>
    </edge>
    <edge id=":C3_c2" function="crossing" crossingEdges="C3C4 C4C3">
        <lane id=":C3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="212.73,470.11 218.27,466.91" outlineShape="211.64,468.43 217.27,465.18 218.18,466.49 219.09,467.28 220.00,467.54 220.90,467.29 219.27,468.64 213.73,471.84 213.57,471.93 213.08,470.88"/>
    </edge>
    <edge id=":C3_c3" function="crossing" crossingEdges="C3D3 D3C3">
        <lane id=":C3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="221.27,480.51 215.73,477.31" outlineShape="220.27,482.24 214.73,479.04 214.64,478.99 215.08,477.99 215.10,476.64 214.77,475.01 214.52,474.30 224.48,480.05 223.74,480.19 222.16,480.72 221.01,481.41"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="220.27,482.24 222.00,483.24 231.01,481.51 231.01,479.51 228.16,479.59 225.74,479.81 223.74,480.19 222.16,480.72 221.01,481.41"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="231.01,473.11 231.01,471.11 230.01,469.38 228.27,468.38 227.59,469.82 227.36,471.01 227.59,471.93 228.27,472.58 229.41,472.98"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="222.73,465.18 221.00,464.18 219.00,464.18 217.27,465.18 218.18,466.49 219.09,467.28 220.00,467.54 220.91,467.28 221.82,466.49"/>
    </edge>
    <edge id=":C3_w3" function="walkingarea">
        <lane id=":C3_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="211.73,468.38 209.99,469.38 213.00,478.04 214.73,479.04 215.08,477.99 215.10,476.64 214.77,475.01 214.09,473.09 213.08,470.88"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" disallow="pedestrian" speed="9.79" length="8.54" shape="114.12,296.12 111.66,292.30 109.32,289.57 109.00,289.34"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="114.12,296.12 111.88,290.96 111.14,285.79 111.88,280.62 112.52,279.15"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="114.12,296.12 111.96,290.90 112.20,288.88"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" disallow="pedestrian" speed="9.79" length="4.53" shape="109.00,289.34 107.10,287.94 105.00,287.39"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="112.52,279.15 114.12,275.46"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="112.20,288.88 112.40,287.17 115.41,284.94 121.01,284.19"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="121.01,287.39 117.66,287.84 115.86,289.17 115.70,290.59"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="121.01,287.39 105.00,287.39"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="121.01,287.39 115.69,286.68"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="115.70,290.59 115.60,291.40 116.89,294.52"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="115.69,286.68 115.41,286.64 112.40,284.41 111.96,280.68 114.12,275.46"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="116.89,277.06 115.60,280.18 115.86,282.41 117.01,283.26"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="116.89,277.06 115.00,281.42 114.37,285.79 115.00,290.16 115.29,290.83"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" disallow="pedestrian" speed="10.92" length="3.99" shape="116.89,277.06 114.69,280.39"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="117.01,283.26 117.66,283.74 121.01,284.19"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="115.29,290.83 116.89,294.52"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" disallow="pedestrian" speed="10.92" length="12.39" shape="114.69,280.39 113.91,281.58 110.93,284.81 107.96,286.74 105.00,287.39"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" disallow="pedestrian" speed="9.79" length="9.06" shape="105.00,284.19 107.10,283.64 109.32,282.01 111.66,279.28 111.95,278.82"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="105.00,284.19 121.01,284.19"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" disallow="pedestrian" speed="10.92" length="3.03" shape="105.00,284.19 107.96,284.84"/>
    </edge>
    <edge id=":C4_20" function="internal">
        <lane id=":C4_20_0" index="0" disallow="pedestrian" speed="9.79" length="4.00" shape="111.95,278.82 114.12,275.46"/>
    </edge>
    <edge id=":C4_21" function="internal">
        <lane id=":C4_21_0" index="0" disallow="pedestrian" speed="10.92" length="13.35" shape="107.96,284.84 110.93,286.77 113.91,290.00 116.89,294.52"/>
    </edge>
    <edge id=":C4_c0" function="crossing" crossingEdges="C4C3 C3C4">
        <lane id=":C4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="117.27,291.99 111.73,295.19" outlineShape="118.27,293.72 112.73,296.92 111.25,294.50 110.57,293.55 110.73,293.46 116.27,290.26 118.26,289.53 117.59,290.17 117.36,291.09 117.59,292.28"/>
    </edge>
    <edge id=":C4_c1" function="crossing" crossingEdges="C4B4 B4C4">
        <lane id=":C4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="119.01,282.59 119.01,288.99" outlineShape="121.01,282.59 121.01,288.99 119.41,289.12 118.27,289.52 117.59,290.17 117.37,291.08 117.01,288.99 117.01,282.59 117.37,280.50 117.59,281.41 118.27,282.06 119.41,282.46"/>
    </edge>
    <edge id=":C4_c2" function="crossing" crossingEdges="C4C5 C5C4">
        <lane id=":C4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="111.73,276.39 117.27,279.59" outlineShape="112.73,274.66 118.27,277.86 118.36,277.91 118.27,277.86 117.59,279.30 117.36,280.49 117.59,281.41 118.26,282.05 116.27,281.32 110.73,278.12 110.57,278.03 111.24,277.08"/>
    </edge>
    <edge id=":C4_c3" function="crossing" crossingEdges="C4D4 D4C4">
        <lane id=":C4_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="107.00,288.99 107.00,282.59" outlineShape="105.00,288.99 105.00,282.59 106.09,282.37 107.26,281.71 108.51,280.61 109.00,280.04 109.00,291.54 108.51,290.97 107.26,289.87 106.09,289.21"/>
    </edge>
    <edge id=":C4_w0" function="walkingarea">
        <lane id=":C4_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="105.00,288.99 105.00,290.99 111.00,297.92 112.73,296.92 111.25,294.50 109.84,292.52 108.51,290.97 107.26,289.87 106.09,289.21"/>
    </edge>
    <edge id=":C4_w1" function="walkingarea">
        <lane id=":C4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="118.27,293.72 120.01,292.72 121.01,290.99 121.01,288.99 119.41,289.12 118.27,289.52 117.59,290.17 117.36,291.09 117.59,292.28"/>
    </edge>
    <edge id=":C4_w2" function="walkingarea">
        <lane id=":C4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="121.01,282.59 121.01,280.59 120.01,278.86 118.27,277.86 117.59,279.30 117.36,280.49 117.59,281.41 118.27,282.06 119.41,282.46"/>
    </edge>
    <edge id=":C4_w3" function="walkingarea">
        <lane id=":C4_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="112.73,274.66 111.00,273.66 105.00,280.59 105.00,282.59 106.09,282.37 107.26,281.71 108.51,280.61 109.84,279.06 111.24,277.08"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="224.12,105.59 222.06,102.92 220.00,102.03 218.69,102.59"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="224.12,105.59 216.11,91.73"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="224.12,105.59 222.07,100.64"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="218.69,102.59 217.94,102.92 215.88,105.59"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="222.07,100.64 221.96,100.37 222.40,96.64 225.41,94.41 231.01,93.66"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="231.01,96.86 227.66,97.31 225.86,98.64 225.70,100.06"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="231.01,96.86 226.28,97.41 222.18,99.04 218.72,101.77 218.28,102.36"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" disallow="pedestrian" speed="10.92" length="3.99" shape="231.01,96.86 227.02,96.62"/>
    </edge>
    <edge id=":C5_14" function="internal">
        <lane id=":C5_14_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="225.70,100.06 225.60,100.87 226.89,103.99"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="218.28,102.36 215.88,105.59"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" disallow="pedestrian" speed="10.92" length="12.39" shape="227.02,96.62 225.60,96.54 221.32,95.58 218.16,93.97 216.11,91.73"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" disallow="pedestrian" speed="9.79" length="9.06" shape="218.88,90.13 220.41,91.67 222.93,92.78 226.47,93.44 227.01,93.47"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="218.88,90.13 226.89,103.99"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" disallow="pedestrian" speed="10.92" length="3.03" shape="218.88,90.13 219.81,93.02"/>
    </edge>
    <edge id=":C5_17" function="internal">
        <lane id=":C5_17_0" index="0" disallow="pedestrian" speed="9.79" length="4.00" shape="227.01,93.47 231.01,93.66"/>
    </edge>
    <edge id=":C5_18" function="internal">
        <lane id=":C5_18_0" index="0" disallow="pedestrian" speed="10.92" length="13.35" shape="219.81,93.02 219.62,96.56 218.31,100.75 215.88,105.59"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" disallow="pedestrian" speed="9.79" length="8.54" shape="213.11,103.99 215.19,99.95 216.38,96.56 216.43,96.17"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="213.11,103.99 216.47,99.47 220.57,96.24 225.41,94.31 227.01,94.12"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="213.11,103.99 216.56,99.52 218.42,98.71"/>
    </edge>
    <edge id=":C5_19" function="internal">
        <lane id=":C5_19_0" index="0" disallow="pedestrian" speed="9.79" length="4.53" shape="216.43,96.17 216.69,93.82 216.11,91.73"/>
    </edge>
    <edge id=":C5_20" function="internal">
        <lane id=":C5_20_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="227.01,94.12 231.01,93.66"/>
    </edge>
    <edge id=":C5_21" function="internal">
        <lane id=":C5_21_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="218.42,98.71 220.00,98.03 223.44,99.52 226.89,103.99"/>
    </edge>
    <edge id=":C5_c0" function="crossing" crossingEdges="C5B5 B5C5">
        <lane id=":C5_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="227.27,101.46 221.73,104.66" outlineShape="228.36,103.14 222.73,106.39 221.82,105.08 220.91,104.29 220.00,104.03 219.10,104.29 220.73,102.93 226.27,99.73 228.26,99.00 227.59,99.64 227.36,100.56 227.59,101.75"/>
    </edge>
    <edge id=":C5_c1" function="crossing" crossingEdges="C5C6 C6C5">
        <lane id=":C5_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="229.01,92.06 229.01,98.46" outlineShape="231.01,91.96 231.01,98.56 229.41,98.59 228.27,98.99 227.59,99.64 227.37,100.55 227.01,98.46 227.01,92.06 227.01,91.88 228.16,91.98"/>
    </edge>
    <edge id=":C5_c2" function="crossing" crossingEdges="C5D5 D5C5">
        <lane id=":C5_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="215.73,94.26 221.27,91.06" outlineShape="214.73,92.53 220.27,89.33 221.01,90.16 222.16,90.85 223.74,91.38 224.48,91.52 214.52,97.27 214.77,96.56 215.10,94.93 215.08,93.58"/>
    </edge>
    <edge id=":C5_c3" function="crossing" crossingEdges="C5C4 C4C5">
        <lane id=":C5_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="218.27,104.66 212.73,101.46" outlineShape="217.27,106.39 211.73,103.19 213.08,100.69 213.57,99.64 213.73,99.73 219.27,102.93 220.90,104.29 220.00,104.03 219.09,104.29 218.18,105.08"/>
    </edge>
    <edge id=":C5_w0" function="walkingarea">
        <lane id=":C5_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="217.27,106.39 219.00,107.39 221.00,107.39 222.73,106.39 221.82,105.08 220.91,104.29 220.00,104.03 219.09,104.29 218.18,105.08"/>
    </edge>
    <edge id=":C5_w1" function="walkingarea">
        <lane id=":C5_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="228.27,103.19 230.01,102.19 231.01,100.46 231.01,98.46 229.41,98.59 228.27,98.99 227.59,99.64 227.36,100.56 227.59,101.75"/>
    </edge>
    <edge id=":C5_w2" function="walkingarea">
        <lane id=":C5_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="231.01,92.06 231.01,90.06 222.00,88.33 220.27,89.33 221.01,90.16 222.16,90.85 223.74,91.38 225.74,91.76 228.16,91.98"/>
    </edge>
    <edge id=":C5_w3" function="walkingarea">
        <lane id=":C5_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="214.73,92.53 213.00,93.53 209.99,102.19 211.73,103.19 213.08,100.69 214.09,98.48 214.77,96.56 215.10,94.93 215.08,93.58"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="444.12,105.59 442.06,102.92 440.00,102.03 438.69,102.59"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="444.12,105.59 441.28,101.77 437.82,99.04 433.72,97.41 432.99,97.32"/>
    </edge>
    <edge id=":C6_2" function="internal">
        <lane id=":C6_2_0" index="0" disallow="pedestrian" speed="10.92" length="3.99" shape="444.12,105.59 442.33,102.02"/>
    </edge>
    <edge id=":C6_12" function="internal">
        <lane id=":C6_12_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="438.69,102.59 437.94,102.92 435.88,105.59"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="432.99,97.32 428.99,96.86"/>
    </edge>
    <edge id=":C6_14" function="internal">
        <lane id=":C6_14_0" index="0" disallow="pedestrian" speed="10.92" length="12.39" shape="442.33,102.02 441.69,100.75 440.38,96.56 440.19,93.02 441.12,90.13"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" disallow="pedestrian" speed="9.79" length="9.06" shape="443.89,91.73 443.31,93.82 443.62,96.56 444.81,99.95 445.06,100.43"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="443.89,91.73 435.88,105.59"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" disallow="pedestrian" speed="10.92" length="3.03" shape="443.89,91.73 441.84,93.97"/>
    </edge>
    <edge id=":C6_15" function="internal">
        <lane id=":C6_15_0" index="0" disallow="pedestrian" speed="9.79" length="4.00" shape="445.06,100.43 446.89,103.99"/>
    </edge>
    <edge id=":C6_16" function="internal">
        <lane id=":C6_16_0" index="0" disallow="pedestrian" speed="10.92" length="13.35" shape="441.84,93.97 438.68,95.58 434.40,96.54 428.99,96.86"/>
    </edge>
    <edge id=":C6_6" function="internal">
        <lane id=":C6_6_0" index="0" disallow="pedestrian" speed="9.79" length="8.54" shape="428.99,93.66 433.53,93.44 437.07,92.78 437.43,92.62"/>
    </edge>
    <edge id=":C6_7" function="internal">
        <lane id=":C6_7_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="428.99,93.66 434.59,94.31 439.43,96.24 443.53,99.47 444.49,100.76"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="428.99,93.66 434.59,94.41 436.22,95.62"/>
    </edge>
    <edge id=":C6_17" function="internal">
        <lane id=":C6_17_0" index="0" disallow="pedestrian" speed="9.79" length="4.53" shape="437.43,92.62 439.59,91.67 441.12,90.13"/>
    </edge>
    <edge id=":C6_18" function="internal">
        <lane id=":C6_18_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="444.49,100.76 446.89,103.99"/>
    </edge>
    <edge id=":C6_19" function="internal">
        <lane id=":C6_19_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="436.22,95.62 437.60,96.64 438.04,100.37 435.88,105.59"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="433.11,103.99 434.40,100.87 434.14,98.64 432.99,97.79"/>
    </edge>
    <edge id=":C6_10" function="internal">
        <lane id=":C6_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" shape="433.11,103.99 441.12,90.13"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" shape="433.11,103.99 436.38,99.74"/>
    </edge>
    <edge id=":C6_20" function="internal">
        <lane id=":C6_20_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="432.99,97.79 432.34,97.31 428.99,96.86"/>
    </edge>
    <edge id=":C6_21" function="internal">
        <lane id=":C6_21_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" shape="436.38,99.74 436.56,99.52 440.00,98.03 443.44,99.52 446.89,103.99"/>
    </edge>
    <edge id=":C6_c0" function="crossing" crossingEdges="C6C1 C1C6">
        <lane id=":C6_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="447.27,101.46 441.73,104.66" outlineShape="448.27,103.19 442.73,106.39 442.65,106.44 441.82,105.08 440.91,104.29 440.00,104.03 439.10,104.29 440.73,102.93 446.27,99.73 446.43,99.64 446.92,100.69"/>
    </edge>
    <edge id=":C6_c1" function="crossing" crossingEdges="C6D6 D6C6">
        <lane id=":C6_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="438.73,91.06 444.27,94.26" outlineShape="439.73,89.33 445.27,92.53 444.92,93.58 444.90,94.93 445.23,96.56 445.48,97.27 435.52,91.52 436.26,91.38 437.84,90.85 438.99,90.16"/>
    </edge>
    <edge id=":C6_c2" function="crossing" crossingEdges="C6C5 C5C6">
        <lane id=":C6_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="430.99,98.46 430.99,92.06" outlineShape="428.99,98.56 428.99,91.96 431.84,91.98 432.99,91.88 432.99,92.06 432.99,98.46 432.63,100.55 432.41,99.64 431.73,98.99 430.59,98.59"/>
    </edge>
    <edge id=":C6_c3" function="crossing" crossingEdges="C6B6 B6C6">
        <lane id=":C6_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="438.27,104.66 432.73,101.46" outlineShape="437.27,106.39 431.73,103.19 431.64,103.14 431.73,103.19 432.41,101.75 432.64,100.56 432.41,99.64 431.74,99.00 433.73,99.73 439.27,102.93 440.90,104.29 440.00,104.03 439.09,104.29 438.18,105.08"/>
    </edge>
    <edge id=":C6_w0" function="walkingarea">
        <lane id=":C6_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="437.27,106.39 439.00,107.39 441.00,107.39 442.73,106.39 441.82,105.08 440.91,104.29 440.00,104.03 439.09,104.29 438.18,105.08"/>
    </edge>
    <edge id=":C6_w1" function="walkingarea">
        <lane id=":C6_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="448.27,103.19 450.01,102.19 447.00,93.53 445.27,92.53 444.92,93.58 444.90,94.93 445.23,96.56 445.91,98.48 446.92,100.69"/>
    </edge>
    <edge id=":C6_w2" function="walkingarea">
        <lane id=":C6_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.77" width="4.00" shape="439.73,89.33 438.00,88.33 428.99,90.06 428.99,92.06 431.84,91.98 434.26,91.76 436.26,91.38 437.84,90.85 438.99,90.16"/>
    </edge>
    <edge id=":C6_w3" function="walkingarea">
        <lane id=":C6_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="428.99,98.46 428.99,100.46 429.99,102.19 431.73,103.19 432.41,101.75 432.64,100.56 432.41,99.64 431.73,98.99 430.59,98.59"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="655.88,275.46 658.12,280.62 658.86,285.79 658.12,290.96 657.48,292.43"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="655.88,275.46 658.04,280.68 657.80,282.70"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="657.48,292.43 655.88,296.12"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="657.80,282.70 657.60,284.41 654.59,286.64 648.99,287.39"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="648.99,284.19 652.34,283.74 654.14,282.41 654.30,280.99"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian" speed="7.80" length="14.77" shape="648.99,284.19 654.59,284.94 657.60,287.17 658.04,290.90 657.42,292.39"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="654.30,280.99 654.40,280.18 653.11,277.06"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" disallow="pedestrian" speed="7.80" length="4.04" shape="657.42,292.39 655.88,296.12"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="653.11,294.52 654.40,291.40 654.14,289.17 652.99,288.32"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="653.11,294.52 655.00,290.16 655.63,285.79 655.00,281.42 654.71,280.75"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="652.99,288.32 652.34,287.84 648.99,287.39"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="654.71,280.75 653.11,277.06"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1D6 D6D1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="652.73,279.59 658.27,276.39" outlineShape="651.73,277.86 657.27,274.66 660.74,277.27 659.00,273.66 657.35,274.61 659.27,278.12 653.73,281.32 651.74,282.05 652.41,281.41 652.64,280.49 652.41,279.30"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="650.99,288.99 650.99,282.59" outlineShape="648.99,288.99 648.99,282.59 650.59,282.46 651.73,282.06 652.41,281.41 652.63,280.50 652.99,282.59 652.99,288.99 652.63,291.08 652.41,290.17 651.73,289.52 650.59,289.12"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1D2 D2D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="658.27,295.19 652.73,291.99" outlineShape="657.27,296.92 651.73,293.72 652.41,292.28 652.64,291.09 652.41,290.17 651.74,289.53 653.73,290.26 659.27,293.46 659.01,293.31"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.77" width="4.00" shape="657.27,296.92 659.00,297.92 660.95,293.88 662.11,289.83 662.50,285.79 662.11,281.75 660.95,277.70 659.00,273.66 657.27,274.66 659.05,278.37 660.12,282.08 660.48,285.79 660.12,289.50 659.05,293.21"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="651.73,277.86 649.99,278.86 648.99,280.59 648.99,282.59 650.59,282.46 651.73,282.06 652.41,281.41 652.64,280.49 652.41,279.30"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="648.99,288.99 648.99,290.99 649.99,292.72 651.73,293.72 652.41,292.28 652.64,291.09 652.41,290.17 651.73,289.52 650.59,289.12"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="501.89,562.85 498.53,567.37 494.43,570.60 489.59,572.53 487.99,572.72"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="501.89,562.85 498.44,567.32 496.58,568.13"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="487.99,572.72 483.99,573.18"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="496.58,568.13 495.00,568.81 491.56,567.32 488.11,562.85"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="490.88,561.25 492.94,563.92 495.00,564.81 496.31,564.25"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" disallow="pedestrian" speed="7.80" length="14.77" shape="490.88,561.25 493.04,566.47 492.60,570.20 489.59,572.43 487.99,572.65"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="496.31,564.25 497.06,563.92 499.12,561.25"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" disallow="pedestrian" speed="7.80" length="4.04" shape="487.99,572.65 483.99,573.18"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="483.99,569.98 487.34,569.53 489.14,568.20 489.30,566.78"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="483.99,569.98 488.72,569.43 492.82,567.80 496.28,565.07 496.72,564.48"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="489.30,566.78 489.40,565.97 488.11,562.85"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="496.72,564.48 499.12,561.25"/>
    </edge>
    <edge id=":D2_c0" function="crossing" crossingEdges="D2D1 D1D2">
        <lane id=":D2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="496.73,562.18 502.27,565.38" outlineShape="497.73,560.45 503.27,563.65 502.75,567.96 505.01,564.65 503.36,563.70 501.27,567.11 495.73,563.91 494.10,562.55 495.00,562.81 495.91,562.55 496.82,561.76"/>
    </edge>
    <edge id=":D2_c1" function="crossing" crossingEdges="D2C2 C2D2">
        <lane id=":D2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="487.73,565.38 493.27,562.18" outlineShape="486.73,563.65 492.27,560.45 493.18,561.76 494.09,562.55 495.00,562.81 495.90,562.55 494.27,563.91 488.73,567.11 486.74,567.84 487.41,567.20 487.64,566.28 487.41,565.09"/>
    </edge>
    <edge id=":D2_c2" function="crossing" crossingEdges="D2D3 D3D2">
        <lane id=":D2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="485.99,574.78 485.99,568.38" outlineShape="483.99,574.78 483.99,568.38 485.59,568.25 486.73,567.85 487.41,567.20 487.63,566.29 487.99,568.38 487.99,574.78 487.99,576.48 488.47,576.44 492.55,575.43 496.25,573.75 499.56,571.39 502.48,568.35 505.01,564.65 503.27,563.65 500.95,567.05 498.28,569.83 495.24,572.00 491.85,573.54 488.10,574.47"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.77" width="4.00" shape="483.99,574.78 483.99,576.78 488.47,576.44 492.55,575.43 496.25,573.75 499.56,571.39 502.48,568.35 505.01,564.65 503.27,563.65 500.95,567.05 498.28,569.83 495.24,572.00 491.85,573.54 488.10,574.47"/>
    </edge>
    <edge id=":D2_w1" function="walkingarea">
        <lane id=":D2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="497.73,560.45 496.00,559.45 494.00,559.45 492.27,560.45 493.18,561.76 494.09,562.55 495.00,562.81 495.91,562.55 496.82,561.76"/>
    </edge>
    <edge id=":D2_w2" function="walkingarea">
        <lane id=":D2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="486.73,563.65 484.99,564.65 483.99,566.38 483.99,568.38 485.59,568.25 486.73,567.85 487.41,567.20 487.64,566.28 487.41,565.09"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="176.01,573.18 170.41,572.53 165.57,570.60 161.47,567.37 160.51,566.08"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="176.01,573.18 170.41,572.43 168.78,571.22"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="160.51,566.08 158.11,562.85"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="168.78,571.22 167.40,570.20 166.96,566.47 169.12,561.25"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="171.89,562.85 170.60,565.97 170.86,568.20 172.01,569.05"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" disallow="pedestrian" speed="7.80" length="14.77" shape="171.89,562.85 168.44,567.32 165.00,568.81 161.56,567.32 160.57,566.05"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="172.01,569.05 172.66,569.53 176.01,569.98"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" disallow="pedestrian" speed="7.80" length="4.04" shape="160.57,566.05 158.11,562.85"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="160.88,561.25 162.94,563.92 165.00,564.81 166.31,564.25"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="160.88,561.25 163.72,565.07 167.18,567.80 171.28,569.43 172.01,569.52"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="166.31,564.25 167.06,563.92 169.12,561.25"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="172.01,569.52 176.01,569.98"/>
    </edge>
    <edge id=":D3_c0" function="crossing" crossingEdges="D3D2 D2D3">
        <lane id=":D3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="174.01,568.38 174.01,574.78" outlineShape="176.01,568.38 176.01,574.78 172.01,576.48 176.01,576.78 176.01,574.78 172.01,574.78 172.01,568.38 172.37,566.29 172.59,567.20 173.27,567.85 174.41,568.25"/>
    </edge>
    <edge id=":D3_c1" function="crossing" crossingEdges="D3C3 C3D3">
        <lane id=":D3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="166.73,562.18 172.27,565.38" outlineShape="167.73,560.45 173.27,563.65 172.59,565.09 172.36,566.28 172.59,567.20 173.26,567.84 171.27,567.11 165.73,563.91 164.10,562.55 165.00,562.81 165.91,562.55 166.82,561.76"/>
    </edge>
    <edge id=":D3_c2" function="crossing" crossingEdges="D3D4 D4D3">
        <lane id=":D3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="157.73,565.38 163.27,562.18" outlineShape="156.73,563.65 162.27,560.45 163.18,561.76 164.09,562.55 165.00,562.81 165.90,562.55 164.27,563.91 158.73,567.11 158.99,566.96"/>
    </edge>
    <edge id=":D3_w0" function="walkingarea">
        <lane id=":D3_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.77" width="4.00" shape="156.73,563.65 154.99,564.65 157.52,568.35 160.44,571.39 163.75,573.75 167.45,575.43 171.53,576.44 176.01,576.78 176.01,574.78 171.90,574.47 168.15,573.54 164.76,572.00 161.72,569.83 159.05,567.05"/>
    </edge>
    <edge id=":D3_w1" function="walkingarea">
        <lane id=":D3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="176.01,568.38 176.01,566.38 175.01,564.65 173.27,563.65 172.59,565.09 172.36,566.28 172.59,567.20 173.27,567.85 174.41,568.25"/>
    </edge>
    <edge id=":D3_w2" function="walkingarea">
        <lane id=":D3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="167.73,560.45 166.00,559.45 164.00,559.45 162.27,560.45 163.18,561.76 164.09,562.55 165.00,562.81 165.91,562.55 166.82,561.76"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="4.12,296.12 1.88,290.96 1.14,285.79 1.88,280.62 2.52,279.15"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="4.12,296.12 1.96,290.90 2.20,288.88"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="2.52,279.15 4.12,275.46"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="2.20,288.88 2.40,287.17 5.41,284.94 11.01,284.19"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="11.01,287.39 7.66,287.84 5.86,289.17 5.70,290.59"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" disallow="pedestrian" speed="7.80" length="14.77" shape="11.01,287.39 5.41,286.64 2.40,284.41 1.96,280.68 2.58,279.19"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="5.70,290.59 5.60,291.40 6.89,294.52"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" disallow="pedestrian" speed="7.80" length="4.04" shape="2.58,279.19 4.12,275.46"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="6.89,277.06 5.60,280.18 5.86,282.41 7.01,283.26"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="6.89,277.06 5.00,281.42 4.37,285.79 5.00,290.16 5.29,290.83"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="7.01,283.26 7.66,283.74 11.01,284.19"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="5.29,290.83 6.89,294.52"/>
    </edge>
    <edge id=":D4_c0" function="crossing" crossingEdges="D4D3 D3D4">
        <lane id=":D4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="7.27,291.99 1.73,295.19" outlineShape="8.27,293.72 2.73,296.92 -0.74,294.31 1.00,297.92 2.73,296.92 0.73,293.46 6.27,290.26 8.26,289.53 7.59,290.17 7.36,291.09 7.59,292.28"/>
    </edge>
    <edge id=":D4_c1" function="crossing" crossingEdges="D4C4 C4D4">
        <lane id=":D4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="9.01,282.59 9.01,288.99" outlineShape="11.01,282.59 11.01,288.99 9.41,289.12 8.27,289.52 7.59,290.17 7.37,291.08 7.01,288.99 7.01,282.59 7.37,280.50 7.59,281.41 8.27,282.06 9.41,282.46"/>
    </edge>
    <edge id=":D4_c2" function="crossing" crossingEdges="D4D5 D5D4">
        <lane id=":D4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1.73,276.39 7.27,279.59" outlineShape="2.73,274.66 8.27,277.86 7.59,279.30 7.36,280.49 7.59,281.41 8.26,282.05 6.27,281.32 0.73,278.12 0.99,278.27"/>
    </edge>
    <edge id=":D4_w0" function="walkingarea">
        <lane id=":D4_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.77" width="4.00" shape="2.73,274.66 1.00,273.66 -0.95,277.70 -2.11,281.75 -2.50,285.79 -2.11,289.83 -0.95,293.88 1.00,297.92 2.73,296.92 0.95,293.21 -0.12,289.50 -0.48,285.79 -0.12,282.08 0.95,278.37"/>
    </edge>
    <edge id=":D4_w1" function="walkingarea">
        <lane id=":D4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="8.27,293.72 10.01,292.72 11.01,290.99 11.01,288.99 9.41,289.12 8.27,289.52 7.59,290.17 7.36,291.09 7.59,292.28"/>
    </edge>
    <edge id=":D4_w2" function="walkingarea">
        <lane id=":D4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="11.01,282.59 11.01,280.59 10.01,278.86 8.27,277.86 7.59,279.30 7.36,280.49 7.59,281.41 8.27,282.06 9.41,282.46"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="169.12,10.33 167.06,7.66 165.00,6.77 163.69,7.33"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" disallow="pedestrian" speed="7.80" length="14.77" shape="169.12,10.33 166.96,5.11 167.40,1.38 170.41,-0.85 172.01,-1.07"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="163.69,7.33 162.94,7.66 160.88,10.33"/>
    </edge>
    <edge id=":D5_7" function="internal">
        <lane id=":D5_7_0" index="0" disallow="pedestrian" speed="7.80" length="4.04" shape="172.01,-1.07 176.01,-1.60"/>
    </edge>
    <edge id=":D5_2" function="internal">
        <lane id=":D5_2_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="176.01,1.60 172.66,2.05 170.86,3.38 170.70,4.80"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="176.01,1.60 171.28,2.15 167.18,3.78 163.72,6.51 163.28,7.10"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="170.70,4.80 170.60,5.61 171.89,8.73"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="163.28,7.10 160.88,10.33"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="158.11,8.73 161.47,4.21 165.57,0.98 170.41,-0.95 172.01,-1.14"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="158.11,8.73 161.56,4.26 163.42,3.45"/>
    </edge>
    <edge id=":D5_10" function="internal">
        <lane id=":D5_10_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="172.01,-1.14 176.01,-1.60"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="163.42,3.45 165.00,2.77 168.44,4.26 171.89,8.73"/>
    </edge>
    <edge id=":D5_c0" function="crossing" crossingEdges="D5C5 C5D5">
        <lane id=":D5_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="172.27,6.20 166.73,9.40" outlineShape="173.27,7.93 167.73,11.13 166.82,9.82 165.91,9.03 165.00,8.77 164.10,9.02 165.73,7.67 171.27,4.47 173.26,3.74 172.59,4.38 172.36,5.30 172.59,6.49"/>
    </edge>
    <edge id=":D5_c1" function="crossing" crossingEdges="D5D6 D6D5">
        <lane id=":D5_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="174.01,-3.20 174.01,3.20" outlineShape="176.01,-3.20 176.01,3.20 174.41,3.33 173.27,3.73 172.59,4.38 172.37,5.29 172.01,3.20 172.01,-3.20 172.01,-4.90 171.53,-4.86 167.45,-3.85 163.75,-2.17 160.44,0.19 157.52,3.22 154.99,6.93 156.73,7.93 159.05,4.53 161.72,1.75 164.76,-0.42 168.15,-1.96 171.90,-2.89"/>
    </edge>
    <edge id=":D5_c2" function="crossing" crossingEdges="D5D4 D4D5">
        <lane id=":D5_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="163.27,9.40 157.73,6.20" outlineShape="162.35,11.18 156.64,7.88 157.25,3.62 154.99,6.93 156.73,7.93 158.73,4.47 164.27,7.67 165.90,9.02 165.00,8.77 164.09,9.03 163.18,9.82"/>
    </edge>
    <edge id=":D5_w0" function="walkingarea">
        <lane id=":D5_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="162.27,11.13 164.00,12.13 166.00,12.13 167.73,11.13 166.82,9.82 165.91,9.03 165.00,8.77 164.09,9.03 163.18,9.82"/>
    </edge>
    <edge id=":D5_w1" function="walkingarea">
        <lane id=":D5_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="173.27,7.93 175.01,6.93 176.01,5.20 176.01,3.20 174.41,3.33 173.27,3.73 172.59,4.38 172.36,5.30 172.59,6.49"/>
    </edge>
    <edge id=":D5_w2" function="walkingarea">
        <lane id=":D5_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.77" width="4.00" shape="176.01,-3.20 176.01,-5.20 171.53,-4.86 167.45,-3.85 163.75,-2.17 160.44,0.19 157.52,3.22 154.99,6.93 156.73,7.93 159.05,4.53 161.72,1.75 164.76,-0.42 168.15,-1.96 171.90,-2.89"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="499.12,10.33 497.06,7.66 495.00,6.77 493.69,7.33"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" disallow="pedestrian" speed="11.52" length="14.31" shape="499.12,10.33 496.28,6.51 492.82,3.78 488.72,2.15 487.99,2.06"/>
    </edge>
    <edge id=":D6_6" function="internal">
        <lane id=":D6_6_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="493.69,7.33 492.94,7.66 490.88,10.33"/>
    </edge>
    <edge id=":D6_7" function="internal">
        <lane id=":D6_7_0" index="0" disallow="pedestrian" speed="11.52" length="4.03" shape="487.99,2.06 483.99,1.60"/>
    </edge>
    <edge id=":D6_2" function="internal">
        <lane id=":D6_2_0" index="0" disallow="pedestrian" speed="12.50" length="17.67" shape="483.99,-1.60 489.59,-0.95 494.43,0.98 498.53,4.21 499.49,5.50"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" disallow="pedestrian" speed="7.80" length="7.68" shape="483.99,-1.60 489.59,-0.85 491.22,0.36"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" disallow="pedestrian" speed="12.50" length="4.03" shape="499.49,5.50 501.89,8.73"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" disallow="pedestrian" speed="7.80" length="11.12" shape="491.22,0.36 492.60,1.38 493.04,5.11 490.88,10.33"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="488.11,8.73 489.40,5.61 489.14,3.38 487.99,2.53"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" disallow="pedestrian" speed="7.80" length="14.77" shape="488.11,8.73 491.56,4.26 495.00,2.77 498.44,4.26 499.43,5.53"/>
    </edge>
    <edge id=":D6_10" function="internal">
        <lane id=":D6_10_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="487.99,2.53 487.34,2.05 483.99,1.60"/>
    </edge>
    <edge id=":D6_11" function="internal">
        <lane id=":D6_11_0" index="0" disallow="pedestrian" speed="7.80" length="4.04" shape="499.43,5.53 501.89,8.73"/>
    </edge>
    <edge id=":D6_c0" function="crossing" crossingEdges="D6D1 D1D6">
        <lane id=":D6_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="502.27,6.20 496.73,9.40" outlineShape="503.27,7.93 497.73,11.13 496.82,9.82 495.91,9.03 495.00,8.77 494.10,9.02 495.73,7.67 501.27,4.47 501.01,4.62"/>
    </edge>
    <edge id=":D6_c1" function="crossing" crossingEdges="D6D5 D5D6">
        <lane id=":D6_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="485.99,3.20 485.99,-3.20" outlineShape="483.99,3.20 483.99,-3.30 487.99,-4.90 483.99,-5.20 483.99,-3.20 487.99,-3.20 487.99,3.20 487.63,5.29 487.41,4.38 486.73,3.73 485.59,3.33"/>
    </edge>
    <edge id=":D6_c2" function="crossing" crossingEdges="D6C6 C6D6">
        <lane id=":D6_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="493.27,9.40 487.73,6.20" outlineShape="492.27,11.13 486.64,7.88 487.41,6.49 487.64,5.30 487.41,4.38 486.74,3.74 488.73,4.47 494.27,7.67 495.90,9.02 495.00,8.77 494.09,9.03 493.18,9.82"/>
    </edge>
    <edge id=":D6_w0" function="walkingarea">
        <lane id=":D6_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="492.27,11.13 494.00,12.13 496.00,12.13 497.73,11.13 496.82,9.82 495.91,9.03 495.00,8.77 494.09,9.03 493.18,9.82"/>
    </edge>
    <edge id=":D6_w1" function="walkingarea">
        <lane id=":D6_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.77" width="4.00" shape="503.27,7.93 505.01,6.93 502.48,3.22 499.56,0.19 496.25,-2.17 492.55,-3.85 488.47,-4.86 483.99,-5.20 483.99,-3.20 488.10,-2.89 491.85,-1.96 495.24,-0.42 498.28,1.75 500.95,4.53"/>
    </edge>
    <edge id=":D6_w2" function="walkingarea">
        <lane id=":D6_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="483.99,3.20 483.99,5.20 484.99,6.93 486.73,7.93 487.41,6.49 487.64,5.30 487.41,4.38 486.73,3.73 485.59,3.33"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="87.99" width="2.00" shape="341.01,281.59 428.99,281.59"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="87.99" shape="341.01,284.19 428.99,284.19"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="339.14,293.22 383.13,369.42"/>
        <lane id="A1B2_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="336.89,294.52 380.88,370.72"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="328.13,297.42 284.14,373.62"/>
        <lane id="A1B3_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="325.88,296.12 281.89,372.32"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" allow="pedestrian" speed="13.89" length="87.99" width="2.00" shape="318.99,289.99 231.01,289.99"/>
        <lane id="A1B4_1" index="1" disallow="pedestrian" speed="13.89" length="87.99" shape="318.99,287.39 231.01,287.39"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="320.86,278.36 276.87,202.16"/>
        <lane id="A1B5_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="323.11,277.06 279.12,200.86"/>
    </edge>
    <edge id="A1B6" from="A1" to="B6" priority="-1">
        <lane id="A1B6_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="331.87,274.16 375.86,197.96"/>
        <lane id="A1B6_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="334.12,275.46 378.11,199.26"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="87.99" width="2.00" shape="428.99,289.99 341.01,289.99"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="87.99" shape="428.99,287.39 341.01,287.39"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="438.13,297.42 394.14,373.62"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="435.88,296.12 391.89,372.32"/>
    </edge>
    <edge id="B1B6" from="B1" to="B6" priority="-1">
        <lane id="B1B6_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="430.86,278.36 386.87,202.16"/>
        <lane id="B1B6_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="433.11,277.06 389.12,200.86"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="445.00,281.59 538.99,281.59"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="445.00,284.19 538.99,284.19"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="375.86,373.62 331.87,297.42"/>
        <lane id="B2A1_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="378.11,372.32 334.12,296.12"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="386.87,369.42 430.86,293.22"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="389.12,370.72 433.11,294.52"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.89" length="87.99" width="2.00" shape="373.99,385.25 286.01,385.25"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="13.89" length="87.99" shape="373.99,382.65 286.01,382.65"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="391.14,383.28 438.13,464.68"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="388.89,384.58 435.88,465.98"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="276.87,369.42 320.86,293.22"/>
        <lane id="B3A1_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="279.12,370.72 323.11,294.52"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.89" length="87.99" width="2.00" shape="286.01,376.85 373.99,376.85"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="13.89" length="87.99" shape="286.01,379.45 373.99,379.45"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="265.86,373.62 221.87,297.42"/>
        <lane id="B3B4_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="268.11,372.32 224.12,296.12"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="276.14,387.48 229.14,468.88"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="273.88,386.18 226.89,467.58"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" allow="pedestrian" speed="13.89" length="87.99" width="2.00" shape="231.01,281.59 318.99,281.59"/>
        <lane id="B4A1_1" index="1" disallow="pedestrian" speed="13.89" length="87.99" shape="231.01,284.19 318.99,284.19"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="229.14,293.22 273.13,369.42"/>
        <lane id="B4B3_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="226.89,294.52 270.88,370.72"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="221.87,274.16 265.86,197.96"/>
        <lane id="B4B5_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="224.12,275.46 268.11,199.26"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="215.00,289.99 121.01,289.99"/>
        <lane id="B4C4_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="215.00,287.39 121.01,287.39"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="284.14,197.96 328.13,274.16"/>
        <lane id="B5A1_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="281.89,199.26 325.88,275.46"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="273.13,202.16 229.14,278.36"/>
        <lane id="B5B4_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="270.88,200.86 226.89,277.06"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" allow="pedestrian" speed="13.89" length="87.99" width="2.00" shape="286.01,186.33 373.99,186.33"/>
        <lane id="B5B6_1" index="1" disallow="pedestrian" speed="13.89" length="87.99" shape="286.01,188.93 373.99,188.93"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="268.86,188.30 221.87,106.89"/>
        <lane id="B5C5_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" shape="271.11,187.00 224.12,105.59"/>
    </edge>
    <edge id="B6A1" from="B6" to="A1" priority="-1">
        <lane id="B6A1_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="383.13,202.16 339.14,278.36"/>
        <lane id="B6A1_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="380.88,200.86 336.89,277.06"/>
    </edge>
    <edge id="B6B1" from="B6" to="B1" priority="-1">
        <lane id="B6B1_0" index="0" allow="pedestrian" speed="13.89" length="87.98" width="2.00" shape="394.14,197.96 438.13,274.16"/>
        <lane id="B6B1_1" index="1" disallow="pedestrian" speed="13.89" length="87.98" shape="391.89,199.26 435.88,275.46"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" allow="pedestrian" speed="13.89" length="87.99" width="2.00" shape="373.99,194.73 286.01,194.73"/>
        <lane id="B6B5_1" index="1" disallow="pedestrian" speed="13.89" length="87.99" shape="373.99,192.13 286.01,192.13"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="383.86,184.10 430.86,102.69"/>
        <lane id="B6C6_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" shape="386.12,185.40 433.11,103.99"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="538.99,289.99 445.00,289.99"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="538.99,287.39 445.00,287.39"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="197.98" width="2.00" shape="548.13,297.42 449.14,468.88"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="197.98" shape="545.88,296.12 446.89,467.58"/>
    </edge>
    <edge id="C1C6" from="C1" to="C6" priority="-1">
        <lane id="C1C6_0" index="0" allow="pedestrian" speed="13.89" length="197.99" width="2.00" shape="540.86,278.36 441.87,106.89"/>
        <lane id="C1C6_1" index="1" disallow="pedestrian" speed="13.89" length="197.99" shape="543.11,277.06 444.12,105.59"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="555.00,281.59 648.99,281.59"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="555.00,284.19 648.99,284.19"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="430.86,468.88 383.86,387.48"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="433.11,467.58 386.12,386.18"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="197.98" width="2.00" shape="441.87,464.68 540.86,293.22"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="197.98" shape="444.12,465.98 543.11,294.52"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.89" length="197.99" width="2.00" shape="428.99,480.51 231.01,480.51"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="13.89" length="197.99" shape="428.99,477.91 231.01,477.91"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="446.14,478.54 493.13,559.95"/>
        <lane id="C2D2_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" shape="443.89,479.84 490.88,561.25"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="221.87,464.68 268.86,383.28"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="224.12,465.98 271.11,384.58"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.89" length="197.99" width="2.00" shape="231.01,472.11 428.99,472.11"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="13.89" length="197.99" shape="231.01,474.71 428.99,474.71"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" allow="pedestrian" speed="13.89" length="197.98" width="2.00" shape="210.86,468.88 111.87,297.42"/>
        <lane id="C3C4_1" index="1" disallow="pedestrian" speed="13.89" length="197.98" shape="213.11,467.58 114.12,296.12"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="221.14,482.74 174.14,564.15"/>
        <lane id="C3D3_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" shape="218.88,481.44 171.89,562.85"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="121.01,281.59 215.00,281.59"/>
        <lane id="C4B4_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="121.01,284.19 215.00,284.19"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" allow="pedestrian" speed="13.89" length="197.98" width="2.00" shape="119.14,293.22 218.13,464.68"/>
        <lane id="C4C3_1" index="1" disallow="pedestrian" speed="13.89" length="197.98" shape="116.89,294.52 215.88,465.98"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" allow="pedestrian" speed="13.89" length="197.99" width="2.00" shape="111.87,274.16 210.86,102.69"/>
        <lane id="C4C5_1" index="1" disallow="pedestrian" speed="13.89" length="197.99" shape="114.12,275.46 213.11,103.99"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="105.00,289.99 11.01,289.99"/>
        <lane id="C4D4_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="105.00,287.39 11.01,287.39"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="229.14,102.69 276.14,184.10"/>
        <lane id="C5B5_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" shape="226.89,103.99 273.88,185.40"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" allow="pedestrian" speed="13.89" length="197.99" width="2.00" shape="218.13,106.89 119.14,278.36"/>
        <lane id="C5C4_1" index="1" disallow="pedestrian" speed="13.89" length="197.99" shape="215.88,105.59 116.89,277.06"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" allow="pedestrian" speed="13.89" length="197.99" width="2.00" shape="231.01,91.06 428.99,91.06"/>
        <lane id="C5C6_1" index="1" disallow="pedestrian" speed="13.89" length="197.99" shape="231.01,93.66 428.99,93.66"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="213.86,93.03 166.87,11.63"/>
        <lane id="C5D5_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="216.11,91.73 169.12,10.33"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="438.13,106.89 391.14,188.30"/>
        <lane id="C6B6_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" shape="435.88,105.59 388.89,187.00"/>
    </edge>
    <edge id="C6C1" from="C6" to="C1" priority="-1">
        <lane id="C6C1_0" index="0" allow="pedestrian" speed="13.89" length="197.99" width="2.00" shape="449.14,102.69 548.13,274.16"/>
        <lane id="C6C1_1" index="1" disallow="pedestrian" speed="13.89" length="197.99" shape="446.89,103.99 545.88,275.46"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" allow="pedestrian" speed="13.89" length="197.99" width="2.00" shape="428.99,99.46 231.01,99.46"/>
        <lane id="C6C5_1" index="1" disallow="pedestrian" speed="13.89" length="197.99" shape="428.99,96.86 231.01,96.86"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="438.86,88.83 485.86,7.43"/>
        <lane id="C6D6_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="441.12,90.13 488.11,8.73"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="648.99,289.99 555.00,289.99"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="648.99,287.39 555.00,287.39"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" allow="pedestrian" speed="13.89" length="307.99" width="2.00" shape="658.13,297.42 504.14,564.15"/>
        <lane id="D1D2_1" index="1" disallow="pedestrian" speed="13.89" length="307.99" shape="655.88,296.12 501.89,562.85"/>
    </edge>
    <edge id="D1D6" from="D1" to="D6" priority="-1">
        <lane id="D1D6_0" index="0" allow="pedestrian" speed="13.89" length="307.99" width="2.00" shape="650.86,278.36 496.87,11.63"/>
        <lane id="D1D6_1" index="1" disallow="pedestrian" speed="13.89" length="307.99" shape="653.11,277.06 499.12,10.33"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="485.86,564.15 438.86,482.74"/>
        <lane id="D2C2_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" shape="488.11,562.85 441.12,481.44"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" allow="pedestrian" speed="13.89" length="307.99" width="2.00" shape="496.87,559.95 650.86,293.22"/>
        <lane id="D2D1_1" index="1" disallow="pedestrian" speed="13.89" length="307.99" shape="499.12,561.25 653.11,294.52"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" allow="pedestrian" speed="13.89" length="307.99" width="2.00" shape="483.99,575.78 176.01,575.78"/>
        <lane id="D2D3_1" index="1" disallow="pedestrian" speed="13.89" length="307.99" shape="483.99,573.18 176.01,573.18"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" allow="pedestrian" speed="13.89" length="94.00" width="2.00" shape="166.87,559.95 213.86,478.54"/>
        <lane id="D3C3_1" index="1" disallow="pedestrian" speed="13.89" length="94.00" shape="169.12,561.25 216.11,479.84"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" allow="pedestrian" speed="13.89" length="307.99" width="2.00" shape="176.01,567.38 483.99,567.38"/>
        <lane id="D3D2_1" index="1" disallow="pedestrian" speed="13.89" length="307.99" shape="176.01,569.98 483.99,569.98"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" allow="pedestrian" speed="13.89" length="307.99" width="2.00" shape="155.86,564.15 1.87,297.42"/>
        <lane id="D3D4_1" index="1" disallow="pedestrian" speed="13.89" length="307.99" shape="158.11,562.85 4.12,296.12"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="11.01,281.59 105.00,281.59"/>
        <lane id="D4C4_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="11.01,284.19 105.00,284.19"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" allow="pedestrian" speed="13.89" length="307.99" width="2.00" shape="9.14,293.22 163.13,559.95"/>
        <lane id="D4D3_1" index="1" disallow="pedestrian" speed="13.89" length="307.99" shape="6.89,294.52 160.88,561.25"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" allow="pedestrian" speed="13.89" length="307.99" width="2.00" shape="1.87,274.16 155.86,7.43"/>
        <lane id="D4D5_1" index="1" disallow="pedestrian" speed="13.89" length="307.99" shape="4.12,275.46 158.11,8.73"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="174.14,7.43 221.14,88.83"/>
        <lane id="D5C5_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="171.89,8.73 218.88,90.13"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" allow="pedestrian" speed="13.89" length="307.99" width="2.00" shape="163.13,11.63 9.14,278.36"/>
        <lane id="D5D4_1" index="1" disallow="pedestrian" speed="13.89" length="307.99" shape="160.88,10.33 6.89,277.06"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" allow="pedestrian" speed="13.89" length="307.99" width="2.00" shape="176.01,-4.20 483.99,-4.20"/>
        <lane id="D5D6_1" index="1" disallow="pedestrian" speed="13.89" length="307.99" shape="176.01,-1.60 483.99,-1.60"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="2.00" shape="493.13,11.63 446.14,93.03"/>
        <lane id="D6C6_1" index="1" disallow="pedestrian" speed="13.89" length="93.99" shape="490.88,10.33 443.89,91.73"/>
    </edge>
    <edge id="D6D1" from="D6" to="D1" priority="-1">
        <lane id="D6D1_0" index="0" allow="pedestrian" speed="13.89" length="307.99" width="2.00" shape="504.14,7.43 658.13,274.16"/>
        <lane id="D6D1_1" index="1" disallow="pedestrian" speed="13.89" length="307.99" shape="501.89,8.73 655.88,275.46"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" allow="pedestrian" speed="13.89" length="307.99" width="2.00" shape="483.99,4.20 176.01,4.20"/>
        <lane id="D6D5_1" index="1" disallow="pedestrian" speed="13.89" length="307.99" shape="483.99,1.60 176.01,1.60"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="23" state="rrrrrGGGggrrrrrrrrrrGGGggrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyyrrrrrrrrrryyyyyrrrrrrrrrrr"/>
        <phase duration="24" state="rrrrrrrrrrGGGggrrrrrrrrrrGGGggrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrryyyyyrrrrrrrrrryyyyyrrrrrr"/>
        <phase duration="24" state="GGGggrrrrrrrrrrGGGggrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrrrrrryyyyyrrrrrrrrrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrrrrrGGGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B5" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="B6" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C6" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="D5" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="D6" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="37" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="330.00" y="285.79" incLanes="B2A1_0 B2A1_1 B1A1_0 B1A1_1 B6A1_0 B6A1_1 B5A1_0 B5A1_1 B4A1_0 B4A1_1 B3A1_0 B3A1_1 :A1_w1_0 :A1_w2_0 :A1_w3_0 :A1_w4_0 :A1_w5_0 :A1_w0_0" intLanes=":A1_30_0 :A1_31_0 :A1_2_0 :A1_32_0 :A1_33_0 :A1_34_0 :A1_35_0 :A1_7_0 :A1_36_0 :A1_37_0 :A1_38_0 :A1_39_0 :A1_12_0 :A1_40_0 :A1_41_0 :A1_42_0 :A1_43_0 :A1_17_0 :A1_44_0 :A1_45_0 :A1_46_0 :A1_47_0 :A1_22_0 :A1_48_0 :A1_49_0 :A1_50_0 :A1_51_0 :A1_27_0 :A1_52_0 :A1_53_0 :A1_c0_0 :A1_c1_0 :A1_c2_0 :A1_c3_0 :A1_c4_0 :A1_c5_0" shape="331.00,297.92 340.01,292.72 339.67,291.76 339.76,291.42 340.01,291.18 340.42,291.04 341.01,290.99 341.01,280.59 340.01,280.40 339.76,280.16 339.67,279.82 339.76,279.39 340.01,278.86 331.00,273.66 330.33,274.43 330.00,274.52 329.67,274.43 329.33,274.14 329.00,273.66 319.99,278.86 320.33,279.82 320.24,280.16 319.99,280.40 319.58,280.54 318.99,280.59 318.99,290.99 319.99,291.18 320.24,291.42 320.33,291.76 320.24,292.19 319.99,292.72 329.00,297.92 329.67,297.15 330.00,297.06 330.33,297.15 330.67,297.44">
        <request index="0"  response="100001000001000000000001000001000000" foes="100001000001000001000001000001000000" cont="1"/>
        <request index="1"  response="010001111111000000000011000011000000" foes="010001111111000011000011000011000000" cont="1"/>
        <request index="2"  response="001001111100111100000110000111000000" foes="001001111100111111000111000111000000" cont="0"/>
        <request index="3"  response="000101111000111001111111001111000000" foes="000101111000111001111111001111000000" cont="1"/>
        <request index="4"  response="000011110000110000110000111111000000" foes="000011110000110000110000111111000000" cont="1"/>
        <request index="5"  response="000011100000000000000000100000000000" foes="000011100000100000100000100000000000" cont="1"/>
        <request index="6"  response="100010100000000001000000100000011011" foes="100010100001100001100001100000011111" cont="1"/>
        <request index="7"  response="010010010110000011000010100000011010" foes="010010011111100011100011100000011110" cont="0"/>
        <request index="8"  response="001010010100111111000110100000011000" foes="001010011100111111100111100000011100" cont="1"/>
        <request index="9"  response="000110010000011000011110100000011000" foes="000110011000011000011111100000011000" cont="1"/>
        <request index="10" response="000110000000010000010000000000010000" foes="000110010000010000010000000000010000" cont="1"/>
        <request index="11" response="000101000000110000110000001111110000" foes="000101110000110000110000001111110000" cont="1"/>
        <request index="12" response="100100000001110001010000001111001111" foes="100100110001110001110000001111001111" cont="0"/>
        <request index="13" response="010100001111110011110000001110001110" foes="010100011111110011110000001110001110" cont="1"/>
        <request index="14" response="001100001100001111110000001100001100" foes="001100001100001111110000001100001100" cont="1"/>
        <request index="15" response="001100001000001000000000001000000000" foes="001100001000001000000000001000001000" cont="1"/>
        <request index="16" response="001010011000011000000111111000000000" foes="001010011000011000000111111000011000" cont="1"/>
        <request index="17" response="001001110000111000000111100111100000" foes="001001111000111000000111100111111000" cont="0"/>
        <request index="18" response="101000111001111000000111000111000111" foes="101000111001111000000111000111001111" cont="1"/>
        <request index="19" response="011000000111111000000110000110000110" foes="011000000111111000000110000110000110" cont="1"/>
        <request index="20" response="011000000100000000000100000000000000" foes="011000000100000000000100000100000100" cont="1"/>
        <request index="21" response="010100000100000011011100000000001000" foes="010100001100000011111100001100001100" cont="1"/>
        <request index="22" response="010010010100000011010010110000011000" foes="010010011100000011110011111100011100" cont="0"/>
        <request index="23" response="010001110100000011000010100011111000" foes="010001111100000011100011100111111100" cont="1"/>
        <request index="24" response="110000110100000011000010000011000011" foes="110000111100000011000011000011000011" cont="1"/>
        <request index="25" response="110000000000000010000000000010000010" foes="110000000000000010000010000010000010" cont="1"/>
        <request index="26" response="101000000001111110000000000110000110" foes="101000000001111110000110000110000110" cont="1"/>
        <request index="27" response="100100000001111001111000001110001010" foes="100100000001111001111110001110001110" cont="0"/>
        <request index="28" response="100010000001110001110011111110011110" foes="100010000001110001110011111110011110" cont="1"/>
        <request index="29" response="100001000001100001100001100001111110" foes="100001000001100001100001100001111110" cont="1"/>
        <request index="30" response="000000000000000000000000000000000000" foes="000000100000100000100000100000111111" cont="0"/>
        <request index="31" response="000000000000000000000000000000000000" foes="000000010000010000010000011111110000" cont="0"/>
        <request index="32" response="000000000000000000000000000000000000" foes="000000001000001000001111111000001000" cont="0"/>
        <request index="33" response="000000000000000000000000000000000000" foes="000000000100000111111100000100000100" cont="0"/>
        <request index="34" response="000000000000000000000000000000000000" foes="000000000011111110000010000010000010" cont="0"/>
        <request index="35" response="000000000000000000000000000000000000" foes="000000111111000001000001000001000001" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="440.00" y="285.79" incLanes="C1B1_0 C1B1_1 B6B1_0 B6B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_12_0 :B1_1_0 :B1_13_0 :B1_14_0 :B1_15_0 :B1_16_0 :B1_17_0 :B1_7_0 :B1_18_0 :B1_19_0 :B1_20_0 :B1_21_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="445.00,290.99 445.00,280.59 443.45,279.82 442.50,278.86 441.45,277.51 440.28,275.78 439.00,273.66 429.99,278.86 430.33,279.82 430.24,280.16 429.99,280.40 429.58,280.54 428.99,280.59 428.99,290.99 429.99,291.18 430.24,291.42 430.33,291.76 430.24,292.19 429.99,292.72 439.00,297.92 440.28,295.80 441.45,294.07 442.50,292.72 443.45,291.76 444.28,291.18">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="1"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="1"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="385.00" y="381.05" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_12_0 :B2_1_0 :B2_13_0 :B2_14_0 :B2_15_0 :B2_16_0 :B2_17_0 :B2_7_0 :B2_18_0 :B2_19_0 :B2_20_0 :B2_21_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="383.00,387.98 392.00,382.78 391.89,381.05 392.26,379.75 392.89,378.16 393.81,376.28 395.01,374.12 386.00,368.92 385.33,369.69 385.00,369.78 384.67,369.69 384.33,369.40 384.00,368.92 374.99,374.12 375.33,375.08 375.24,375.42 374.99,375.66 374.58,375.80 373.99,375.85 373.99,386.25 376.47,386.30 378.55,386.44 380.25,386.68 381.55,387.02 382.47,387.45">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="1"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="1"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="275.00" y="381.05" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B4B3_0 B4B3_1 C3B3_0 C3B3_1 :B3_w1_0 :B3_w2_0 :B3_w3_0 :B3_w0_0" intLanes=":B3_12_0 :B3_13_0 :B3_14_0 :B3_15_0 :B3_4_0 :B3_16_0 :B3_17_0 :B3_18_0 :B3_19_0 :B3_20_0 :B3_10_0 :B3_21_0 :B3_c0_0 :B3_c1_0 :B3_c2_0 :B3_c3_0" shape="286.01,386.25 286.01,375.85 285.01,375.66 284.76,375.42 284.67,375.08 284.76,374.65 285.01,374.12 276.00,368.92 275.33,369.69 275.00,369.78 274.67,369.69 274.33,369.40 274.00,368.92 264.99,374.12 266.19,376.28 267.11,378.16 267.74,379.75 268.11,381.05 268.19,382.06 268.00,382.78 277.00,387.98 278.45,387.02 279.75,386.68 281.45,386.44 283.53,386.30">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="1"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="1"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B4" type="traffic_light" x="220.00" y="285.79" incLanes="B3B4_0 B3B4_1 A1B4_0 A1B4_1 B5B4_0 B5B4_1 C4B4_0 C4B4_1 :B4_w1_0 :B4_w2_0 :B4_w3_0 :B4_w0_0" intLanes=":B4_12_0 :B4_13_0 :B4_14_0 :B4_15_0 :B4_4_0 :B4_16_0 :B4_17_0 :B4_18_0 :B4_19_0 :B4_20_0 :B4_10_0 :B4_21_0 :B4_c0_0 :B4_c1_0 :B4_c2_0 :B4_c3_0" shape="221.00,297.92 230.01,292.72 229.67,291.76 229.76,291.42 230.01,291.18 230.42,291.04 231.01,290.99 231.01,280.59 230.01,280.40 229.76,280.16 229.67,279.82 229.76,279.39 230.01,278.86 221.00,273.66 219.72,275.78 218.55,277.51 217.50,278.86 216.55,279.82 215.72,280.40 215.00,280.59 215.00,290.99 216.55,291.76 217.50,292.72 218.55,294.07 219.72,295.80">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="1"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="1"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B5" type="traffic_light" x="275.00" y="190.53" incLanes="A1B5_0 A1B5_1 B6B5_0 B6B5_1 C5B5_0 C5B5_1 B4B5_0 B4B5_1 :B5_w1_0 :B5_w2_0 :B5_w3_0 :B5_w0_0" intLanes=":B5_12_0 :B5_1_0 :B5_13_0 :B5_14_0 :B5_15_0 :B5_16_0 :B5_17_0 :B5_7_0 :B5_18_0 :B5_19_0 :B5_20_0 :B5_21_0 :B5_c0_0 :B5_c1_0 :B5_c2_0 :B5_c3_0" shape="276.00,202.66 285.01,197.46 284.67,196.50 284.76,196.16 285.01,195.92 285.42,195.78 286.01,195.73 286.01,185.33 283.53,185.28 281.45,185.14 279.75,184.90 278.45,184.56 277.53,184.13 277.00,183.60 268.00,188.80 268.11,190.53 267.75,191.83 267.11,193.42 266.19,195.30 264.99,197.46 274.00,202.66 274.67,201.89 275.00,201.80 275.33,201.89 275.67,202.18">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="1"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="1"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B6" type="traffic_light" x="385.00" y="190.53" incLanes="B1B6_0 B1B6_1 C6B6_0 C6B6_1 B5B6_0 B5B6_1 A1B6_0 A1B6_1 :B6_w1_0 :B6_w2_0 :B6_w3_0 :B6_w0_0" intLanes=":B6_12_0 :B6_13_0 :B6_14_0 :B6_15_0 :B6_4_0 :B6_16_0 :B6_17_0 :B6_18_0 :B6_19_0 :B6_20_0 :B6_10_0 :B6_21_0 :B6_c0_0 :B6_c1_0 :B6_c2_0 :B6_c3_0" shape="386.00,202.66 395.01,197.46 393.81,195.30 392.89,193.42 392.25,191.83 391.89,190.53 391.81,189.52 392.00,188.80 383.00,183.60 381.55,184.56 380.25,184.90 378.55,185.14 376.47,185.28 373.99,185.33 373.99,195.73 374.99,195.92 375.24,196.16 375.33,196.50 375.24,196.93 374.99,197.46 384.00,202.66 384.67,201.89 385.00,201.80 385.33,201.89 385.67,202.18">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="1"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="1"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="550.00" y="285.79" incLanes="D1C1_0 D1C1_1 C6C1_0 C6C1_1 B1C1_0 B1C1_1 C2C1_0 C2C1_1 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_12_0 :C1_1_0 :C1_13_0 :C1_14_0 :C1_15_0 :C1_16_0 :C1_17_0 :C1_7_0 :C1_18_0 :C1_19_0 :C1_20_0 :C1_21_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="555.00,290.99 555.00,280.59 553.45,279.82 552.50,278.86 551.45,277.51 550.28,275.78 549.00,273.66 539.99,278.86 540.33,279.82 540.24,280.16 539.99,280.40 539.58,280.54 538.99,280.59 538.99,290.99 539.99,291.18 540.24,291.42 540.33,291.76 540.24,292.19 539.99,292.72 549.00,297.92 550.28,295.80 551.45,294.07 552.50,292.72 553.45,291.76 554.28,291.18">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="1"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="1"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="440.00" y="476.31" incLanes="D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1 C3C2_0 C3C2_1 :C2_w1_0 :C2_w2_0 :C2_w3_0 :C2_w0_0" intLanes=":C2_12_0 :C2_1_0 :C2_13_0 :C2_14_0 :C2_15_0 :C2_16_0 :C2_17_0 :C2_7_0 :C2_18_0 :C2_19_0 :C2_20_0 :C2_21_0 :C2_c0_0 :C2_c1_0 :C2_c2_0 :C2_c3_0" shape="438.00,483.24 447.00,478.04 446.89,476.31 447.25,475.01 447.89,473.42 448.81,471.54 450.01,469.38 441.00,464.18 440.33,464.95 440.00,465.04 439.67,464.95 439.33,464.66 439.00,464.18 429.99,469.38 430.33,470.34 430.24,470.68 429.99,470.92 429.58,471.06 428.99,471.11 428.99,481.51 431.47,481.56 433.55,481.70 435.25,481.94 436.55,482.28 437.47,482.71">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="1"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="1"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="220.00" y="476.31" incLanes="C2C3_0 C2C3_1 B3C3_0 B3C3_1 C4C3_0 C4C3_1 D3C3_0 D3C3_1 :C3_w1_0 :C3_w2_0 :C3_w3_0 :C3_w0_0" intLanes=":C3_12_0 :C3_13_0 :C3_14_0 :C3_15_0 :C3_4_0 :C3_16_0 :C3_17_0 :C3_18_0 :C3_19_0 :C3_20_0 :C3_10_0 :C3_21_0 :C3_c0_0 :C3_c1_0 :C3_c2_0 :C3_c3_0" shape="231.01,481.51 231.01,471.11 230.01,470.92 229.76,470.68 229.67,470.34 229.76,469.91 230.01,469.38 221.00,464.18 220.33,464.95 220.00,465.04 219.67,464.95 219.33,464.66 219.00,464.18 209.99,469.38 211.19,471.54 212.11,473.42 212.75,475.01 213.11,476.31 213.19,477.32 213.00,478.04 222.00,483.24 223.45,482.28 224.75,481.94 226.45,481.70 228.53,481.56">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="1"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="1"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C4" type="traffic_light" x="110.00" y="285.79" incLanes="C3C4_0 C3C4_1 B4C4_0 B4C4_1 C5C4_0 C5C4_1 D4C4_0 D4C4_1 :C4_w1_0 :C4_w2_0 :C4_w3_0 :C4_w0_0" intLanes=":C4_12_0 :C4_13_0 :C4_14_0 :C4_15_0 :C4_4_0 :C4_16_0 :C4_17_0 :C4_18_0 :C4_19_0 :C4_20_0 :C4_10_0 :C4_21_0 :C4_c0_0 :C4_c1_0 :C4_c2_0 :C4_c3_0" shape="111.00,297.92 120.01,292.72 119.67,291.76 119.76,291.42 120.01,291.18 120.42,291.04 121.01,290.99 121.01,280.59 120.01,280.40 119.76,280.16 119.67,279.82 119.76,279.39 120.01,278.86 111.00,273.66 109.72,275.78 108.55,277.51 107.50,278.86 106.55,279.82 105.72,280.40 105.00,280.59 105.00,290.99 106.55,291.76 107.50,292.72 108.55,294.07 109.72,295.80">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="1"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="1"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C5" type="traffic_light" x="220.00" y="95.26" incLanes="B5C5_0 B5C5_1 C6C5_0 C6C5_1 D5C5_0 D5C5_1 C4C5_0 C4C5_1 :C5_w1_0 :C5_w2_0 :C5_w3_0 :C5_w0_0" intLanes=":C5_12_0 :C5_1_0 :C5_13_0 :C5_14_0 :C5_15_0 :C5_16_0 :C5_17_0 :C5_7_0 :C5_18_0 :C5_19_0 :C5_20_0 :C5_21_0 :C5_c0_0 :C5_c1_0 :C5_c2_0 :C5_c3_0" shape="221.00,107.39 230.01,102.19 229.67,101.23 229.76,100.89 230.01,100.65 230.42,100.51 231.01,100.46 231.01,90.06 228.53,90.01 226.45,89.87 224.75,89.63 223.45,89.29 222.53,88.86 222.00,88.33 213.00,93.53 213.11,95.26 212.74,96.56 212.11,98.15 211.19,100.03 209.99,102.19 219.00,107.39 219.67,106.62 220.00,106.53 220.33,106.62 220.67,106.91">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="1"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="1"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C6" type="traffic_light" x="440.00" y="95.26" incLanes="C1C6_0 C1C6_1 D6C6_0 D6C6_1 C5C6_0 C5C6_1 B6C6_0 B6C6_1 :C6_w1_0 :C6_w2_0 :C6_w3_0 :C6_w0_0" intLanes=":C6_12_0 :C6_13_0 :C6_14_0 :C6_15_0 :C6_4_0 :C6_16_0 :C6_17_0 :C6_18_0 :C6_19_0 :C6_20_0 :C6_10_0 :C6_21_0 :C6_c0_0 :C6_c1_0 :C6_c2_0 :C6_c3_0" shape="441.00,107.39 450.01,102.19 448.81,100.03 447.89,98.15 447.26,96.56 446.89,95.26 446.81,94.25 447.00,93.53 438.00,88.33 436.55,89.29 435.25,89.63 433.55,89.87 431.47,90.01 428.99,90.06 428.99,100.46 429.99,100.65 430.24,100.89 430.33,101.23 430.24,101.66 429.99,102.19 439.00,107.39 439.67,106.62 440.00,106.53 440.33,106.62 440.67,106.91">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="1"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="1"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="660.00" y="285.79" incLanes="D6D1_0 D6D1_1 C1D1_0 C1D1_1 D2D1_0 D2D1_1 :D1_w1_0 :D1_w2_0 :D1_w0_0" intLanes=":D1_6_0 :D1_7_0 :D1_8_0 :D1_9_0 :D1_10_0 :D1_11_0 :D1_c0_0 :D1_c1_0 :D1_c2_0" shape="659.00,273.66 649.99,278.86 650.33,279.82 650.24,280.16 649.99,280.40 649.58,280.54 648.99,280.59 648.99,290.99 649.99,291.18 650.24,291.42 650.33,291.76 650.24,292.19 649.99,292.72 659.00,297.92 660.95,293.88 662.11,289.83 662.50,285.79 662.11,281.75 660.95,277.70">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="D2" type="traffic_light" x="495.00" y="571.58" incLanes="D1D2_0 D1D2_1 C2D2_0 C2D2_1 D3D2_0 D3D2_1 :D2_w1_0 :D2_w2_0 :D2_w0_0" intLanes=":D2_6_0 :D2_7_0 :D2_8_0 :D2_9_0 :D2_10_0 :D2_11_0 :D2_c0_0 :D2_c1_0 :D2_c2_0" shape="505.01,564.65 496.00,559.45 495.33,560.22 495.00,560.31 494.67,560.22 494.33,559.93 494.00,559.45 484.99,564.65 485.33,565.61 485.24,565.95 484.99,566.19 484.58,566.33 483.99,566.38 483.99,576.78 488.47,576.44 492.55,575.43 496.25,573.75 499.56,571.39 502.48,568.35">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="D3" type="traffic_light" x="165.00" y="571.58" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1 D4D3_0 D4D3_1 :D3_w1_0 :D3_w2_0 :D3_w0_0" intLanes=":D3_6_0 :D3_7_0 :D3_8_0 :D3_9_0 :D3_10_0 :D3_11_0 :D3_c0_0 :D3_c1_0 :D3_c2_0" shape="176.01,576.78 176.01,566.38 175.01,566.19 174.76,565.95 174.67,565.61 174.76,565.18 175.01,564.65 166.00,559.45 165.33,560.22 165.00,560.31 164.67,560.22 164.33,559.93 164.00,559.45 154.99,564.65 157.52,568.35 160.44,571.39 163.75,573.75 167.45,575.43 171.53,576.44">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="D4" type="traffic_light" x="0.00" y="285.79" incLanes="D3D4_0 D3D4_1 C4D4_0 C4D4_1 D5D4_0 D5D4_1 :D4_w1_0 :D4_w2_0 :D4_w0_0" intLanes=":D4_6_0 :D4_7_0 :D4_8_0 :D4_9_0 :D4_10_0 :D4_11_0 :D4_c0_0 :D4_c1_0 :D4_c2_0" shape="1.00,297.92 10.01,292.72 9.67,291.76 9.76,291.42 10.01,291.18 10.42,291.04 11.01,290.99 11.01,280.59 10.01,280.40 9.76,280.16 9.67,279.82 9.76,279.39 10.01,278.86 1.00,273.66 -0.95,277.70 -2.11,281.75 -2.50,285.79 -2.11,289.83 -0.95,293.88">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="D5" type="traffic_light" x="165.00" y="0.00" incLanes="C5D5_0 C5D5_1 D6D5_0 D6D5_1 D4D5_0 D4D5_1 :D5_w1_0 :D5_w2_0 :D5_w0_0" intLanes=":D5_6_0 :D5_7_0 :D5_8_0 :D5_9_0 :D5_10_0 :D5_11_0 :D5_c0_0 :D5_c1_0 :D5_c2_0" shape="166.00,12.13 175.01,6.93 174.67,5.97 174.76,5.63 175.01,5.39 175.42,5.25 176.01,5.20 176.01,-5.20 171.53,-4.86 167.45,-3.85 163.75,-2.17 160.44,0.19 157.52,3.22 154.99,6.93 164.00,12.13 164.67,11.36 165.00,11.27 165.33,11.36 165.67,11.65">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="D6" type="traffic_light" x="495.00" y="0.00" incLanes="D1D6_0 D1D6_1 D5D6_0 D5D6_1 C6D6_0 C6D6_1 :D6_w1_0 :D6_w2_0 :D6_w0_0" intLanes=":D6_6_0 :D6_7_0 :D6_8_0 :D6_9_0 :D6_10_0 :D6_11_0 :D6_c0_0 :D6_c1_0 :D6_c2_0" shape="496.00,12.13 505.01,6.93 502.48,3.22 499.56,0.19 496.25,-2.17 492.55,-3.85 488.47,-4.86 483.99,-5.20 483.99,5.20 484.99,5.39 485.24,5.63 485.33,5.97 485.24,6.40 484.99,6.93 494.00,12.13 494.67,11.36 495.00,11.27 495.33,11.36 495.67,11.65">
        <request index="0" response="101000000" foes="101001000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>

    <junction id=":A1_30_0" type="internal" x="328.69" y="293.12" incLanes=":A1_0_0" intLanes=":A1_6_0 :A1_12_0 :A1_18_0 :A1_24_0 :A1_c0_0 :A1_c5_0"/>
    <junction id=":A1_31_0" type="internal" x="322.99" y="287.85" incLanes=":A1_1_0" intLanes=":A1_6_0 :A1_7_0 :A1_12_0 :A1_13_0 :A1_18_0 :A1_19_0 :A1_24_0 :A1_25_0 :A1_26_0 :A1_27_0 :A1_28_0 :A1_29_0 :A1_c0_0 :A1_c4_0"/>
    <junction id=":A1_32_0" type="internal" x="331.88" y="290.96" incLanes=":A1_3_0 B5A1_1" intLanes=":A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_17_0 :A1_21_0 :A1_22_0 :A1_23_0 :A1_27_0 :A1_28_0 :A1_29_0 :A1_c0_0 :A1_c2_0"/>
    <junction id=":A1_33_0" type="internal" x="332.07" y="291.17" incLanes=":A1_4_0 B5A1_1" intLanes=":A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_16_0 :A1_17_0 :A1_22_0 :A1_23_0 :A1_28_0 :A1_29_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_34_0" type="internal" x="335.70" y="290.59" incLanes=":A1_5_0" intLanes=":A1_11_0 :A1_17_0 :A1_23_0 :A1_29_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_35_0" type="internal" x="328.28" y="292.89" incLanes=":A1_6_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_11_0 :A1_12_0 :A1_17_0 :A1_18_0 :A1_23_0 :A1_24_0 :A1_29_0 :A1_c1_0 :A1_c5_0"/>
    <junction id=":A1_36_0" type="internal" x="335.41" y="286.74" incLanes=":A1_8_0 B4A1_1" intLanes=":A1_2_0 :A1_3_0 :A1_4_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_17_0 :A1_18_0 :A1_19_0 :A1_20_0 :A1_21_0 :A1_22_0 :A1_26_0 :A1_27_0 :A1_28_0 :A1_c1_0 :A1_c3_0"/>
    <junction id=":A1_37_0" type="internal" x="335.69" y="286.68" incLanes=":A1_9_0 B4A1_1" intLanes=":A1_3_0 :A1_4_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_21_0 :A1_22_0 :A1_27_0 :A1_28_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_38_0" type="internal" x="337.01" y="283.26" incLanes=":A1_10_0" intLanes=":A1_4_0 :A1_16_0 :A1_22_0 :A1_28_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_39_0" type="internal" x="335.29" y="290.83" incLanes=":A1_11_0" intLanes=":A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_16_0 :A1_17_0 :A1_22_0 :A1_23_0 :A1_28_0 :A1_29_0 :A1_c0_0 :A1_c2_0"/>
    <junction id=":A1_40_0" type="internal" x="333.53" y="281.58" incLanes=":A1_13_0 B3A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_16_0 :A1_17_0 :A1_18_0 :A1_19_0 :A1_22_0 :A1_23_0 :A1_24_0 :A1_25_0 :A1_26_0 :A1_27_0 :A1_c2_0 :A1_c4_0"/>
    <junction id=":A1_41_0" type="internal" x="333.62" y="281.31" incLanes=":A1_14_0 B3A1_1" intLanes=":A1_2_0 :A1_3_0 :A1_8_0 :A1_9_0 :A1_16_0 :A1_17_0 :A1_18_0 :A1_19_0 :A1_20_0 :A1_21_0 :A1_26_0 :A1_27_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_42_0" type="internal" x="331.31" y="278.46" incLanes=":A1_15_0" intLanes=":A1_3_0 :A1_9_0 :A1_21_0 :A1_27_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_43_0" type="internal" x="337.01" y="283.73" incLanes=":A1_16_0" intLanes=":A1_3_0 :A1_4_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_21_0 :A1_22_0 :A1_27_0 :A1_28_0 :A1_c1_0 :A1_c3_0"/>
    <junction id=":A1_44_0" type="internal" x="328.12" y="280.62" incLanes=":A1_18_0 B2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_21_0 :A1_22_0 :A1_23_0 :A1_24_0 :A1_27_0 :A1_28_0 :A1_29_0 :A1_c3_0 :A1_c5_0"/>
    <junction id=":A1_45_0" type="internal" x="327.93" y="280.41" incLanes=":A1_19_0 B2A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_7_0 :A1_8_0 :A1_13_0 :A1_14_0 :A1_21_0 :A1_22_0 :A1_23_0 :A1_24_0 :A1_25_0 :A1_26_0 :A1_c3_0 :A1_c4_0"/>
    <junction id=":A1_46_0" type="internal" x="324.30" y="280.99" incLanes=":A1_20_0" intLanes=":A1_2_0 :A1_8_0 :A1_14_0 :A1_26_0 :A1_c3_0 :A1_c4_0"/>
    <junction id=":A1_47_0" type="internal" x="331.72" y="278.69" incLanes=":A1_21_0" intLanes=":A1_2_0 :A1_3_0 :A1_8_0 :A1_9_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_17_0 :A1_18_0 :A1_19_0 :A1_26_0 :A1_27_0 :A1_c2_0 :A1_c4_0"/>
    <junction id=":A1_48_0" type="internal" x="324.59" y="284.84" incLanes=":A1_23_0 B1A1_1" intLanes=":A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_17_0 :A1_18_0 :A1_19_0 :A1_26_0 :A1_27_0 :A1_28_0 :A1_29_0 :A1_c0_0 :A1_c4_0"/>
    <junction id=":A1_49_0" type="internal" x="324.31" y="284.90" incLanes=":A1_24_0 B1A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_6_0 :A1_7_0 :A1_12_0 :A1_13_0 :A1_18_0 :A1_19_0 :A1_26_0 :A1_27_0 :A1_28_0 :A1_29_0 :A1_c4_0 :A1_c5_0"/>
    <junction id=":A1_50_0" type="internal" x="322.99" y="288.32" incLanes=":A1_25_0" intLanes=":A1_1_0 :A1_7_0 :A1_13_0 :A1_19_0 :A1_c4_0 :A1_c5_0"/>
    <junction id=":A1_51_0" type="internal" x="324.71" y="280.75" incLanes=":A1_26_0" intLanes=":A1_1_0 :A1_2_0 :A1_7_0 :A1_8_0 :A1_13_0 :A1_14_0 :A1_19_0 :A1_20_0 :A1_21_0 :A1_22_0 :A1_23_0 :A1_24_0 :A1_c3_0 :A1_c5_0"/>
    <junction id=":A1_52_0" type="internal" x="326.47" y="290.00" incLanes=":A1_28_0 B6A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_16_0 :A1_17_0 :A1_18_0 :A1_22_0 :A1_23_0 :A1_24_0 :A1_c1_0 :A1_c5_0"/>
    <junction id=":A1_53_0" type="internal" x="326.38" y="290.27" incLanes=":A1_29_0 B6A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_11_0 :A1_12_0 :A1_17_0 :A1_18_0 :A1_23_0 :A1_24_0 :A1_c0_0 :A1_c5_0"/>
    <junction id=":B1_12_0" type="internal" x="438.05" y="292.76" incLanes=":B1_0_0" intLanes=":B1_4_0 :B1_8_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_13_0" type="internal" x="442.04" y="286.74" incLanes=":B1_2_0 A1B1_1" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_14_0" type="internal" x="441.00" y="282.24" incLanes=":B1_3_0" intLanes=":B1_7_0 :B1_11_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_15_0" type="internal" x="437.48" y="292.43" incLanes=":B1_4_0" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_7_0 :B1_8_0 :B1_11_0 :B1_c1_0 :B1_c3_0"/>
    <junction id=":B1_16_0" type="internal" x="437.80" y="282.70" incLanes=":B1_5_0 B2B1_1" intLanes=":B1_1_0 :B1_2_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_17_0" type="internal" x="434.30" y="280.99" incLanes=":B1_6_0" intLanes=":B1_2_0 :B1_10_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_18_0" type="internal" x="434.31" y="284.90" incLanes=":B1_8_0 C1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_19_0" type="internal" x="432.99" y="288.32" incLanes=":B1_9_0" intLanes=":B1_1_0 :B1_5_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_20_0" type="internal" x="434.71" y="280.75" incLanes=":B1_10_0" intLanes=":B1_1_0 :B1_2_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_c1_0 :B1_c3_0"/>
    <junction id=":B1_21_0" type="internal" x="435.31" y="291.19" incLanes=":B1_11_0 B6B1_1" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_7_0 :B1_8_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_12_0" type="internal" x="377.99" y="382.84" incLanes=":B2_0_0" intLanes=":B2_4_0 :B2_8_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_13_0" type="internal" x="385.19" y="383.29" incLanes=":B2_2_0 A1B2_1" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_14_0" type="internal" x="388.57" y="380.14" incLanes=":B2_3_0" intLanes=":B2_7_0 :B2_11_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_15_0" type="internal" x="377.99" y="382.19" incLanes=":B2_4_0" intLanes=":B2_0_0 :B2_1_0 :B2_2_0 :B2_7_0 :B2_8_0 :B2_11_0 :B2_c1_0 :B2_c3_0"/>
    <junction id=":B2_16_0" type="internal" x="386.58" y="377.60" incLanes=":B2_5_0 B3B2_1" intLanes=":B2_1_0 :B2_2_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_17_0" type="internal" x="386.31" y="373.72" incLanes=":B2_6_0" intLanes=":B2_2_0 :B2_10_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_18_0" type="internal" x="382.93" y="375.67" incLanes=":B2_8_0 C2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_19_0" type="internal" x="379.30" y="376.25" incLanes=":B2_9_0" intLanes=":B2_1_0 :B2_5_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_20_0" type="internal" x="386.72" y="373.95" incLanes=":B2_10_0" intLanes=":B2_1_0 :B2_2_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_c1_0 :B2_c3_0"/>
    <junction id=":B2_21_0" type="internal" x="377.98" y="379.69" incLanes=":B2_11_0 B1B2_1" intLanes=":B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_7_0 :B2_8_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B3_12_0" type="internal" x="277.57" y="383.69" incLanes=":B3_0_0" intLanes=":B3_4_0 :B3_8_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B3_13_0" type="internal" x="270.51" y="375.55" incLanes=":B3_1_0" intLanes=":B3_4_0 :B3_5_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0 :B3_c0_0 :B3_c2_0"/>
    <junction id=":B3_14_0" type="internal" x="278.78" y="380.69" incLanes=":B3_2_0 B4B3_1" intLanes=":B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_10_0 :B3_11_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_15_0" type="internal" x="282.01" y="378.52" incLanes=":B3_3_0" intLanes=":B3_7_0 :B3_11_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_16_0" type="internal" x="278.62" y="376.57" incLanes=":B3_5_0 C3B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_17_0" type="internal" x="276.31" y="373.72" incLanes=":B3_6_0" intLanes=":B3_2_0 :B3_10_0 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_18_0" type="internal" x="282.01" y="378.99" incLanes=":B3_7_0" intLanes=":B3_2_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_10_0 :B3_11_0 :B3_c0_0 :B3_c2_0"/>
    <junction id=":B3_19_0" type="internal" x="272.67" y="374.29" incLanes=":B3_8_0 B2B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_4_0 :B3_5_0 :B3_10_0 :B3_11_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_20_0" type="internal" x="269.94" y="375.88" incLanes=":B3_9_0" intLanes=":B3_1_0 :B3_5_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_21_0" type="internal" x="273.16" y="382.34" incLanes=":B3_11_0 A1B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_7_0 :B3_8_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B4_12_0" type="internal" x="219.00" y="289.34" incLanes=":B4_0_0" intLanes=":B4_4_0 :B4_8_0 :B4_c0_0 :B4_c3_0"/>
    <junction id=":B4_13_0" type="internal" x="222.52" y="279.15" incLanes=":B4_1_0" intLanes=":B4_4_0 :B4_5_0 :B4_8_0 :B4_9_0 :B4_10_0 :B4_11_0 :B4_c0_0 :B4_c2_0"/>
    <junction id=":B4_14_0" type="internal" x="222.20" y="288.88" incLanes=":B4_2_0 B5B4_1" intLanes=":B4_4_0 :B4_5_0 :B4_6_0 :B4_7_0 :B4_10_0 :B4_11_0 :B4_c0_0 :B4_c1_0"/>
    <junction id=":B4_15_0" type="internal" x="225.70" y="290.59" incLanes=":B4_3_0" intLanes=":B4_7_0 :B4_11_0 :B4_c0_0 :B4_c1_0"/>
    <junction id=":B4_16_0" type="internal" x="225.69" y="286.68" incLanes=":B4_5_0 C4B4_1" intLanes=":B4_1_0 :B4_2_0 :B4_7_0 :B4_8_0 :B4_9_0 :B4_10_0 :B4_c1_0 :B4_c2_0"/>
    <junction id=":B4_17_0" type="internal" x="227.01" y="283.26" incLanes=":B4_6_0" intLanes=":B4_2_0 :B4_10_0 :B4_c1_0 :B4_c2_0"/>
    <junction id=":B4_18_0" type="internal" x="225.29" y="290.83" incLanes=":B4_7_0" intLanes=":B4_2_0 :B4_3_0 :B4_4_0 :B4_5_0 :B4_10_0 :B4_11_0 :B4_c0_0 :B4_c2_0"/>
    <junction id=":B4_19_0" type="internal" x="224.69" y="280.39" incLanes=":B4_8_0 B3B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_4_0 :B4_5_0 :B4_10_0 :B4_11_0 :B4_c2_0 :B4_c3_0"/>
    <junction id=":B4_20_0" type="internal" x="221.95" y="278.82" incLanes=":B4_9_0" intLanes=":B4_1_0 :B4_5_0 :B4_c2_0 :B4_c3_0"/>
    <junction id=":B4_21_0" type="internal" x="217.96" y="284.84" incLanes=":B4_11_0 A1B4_1" intLanes=":B4_1_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_7_0 :B4_8_0 :B4_c0_0 :B4_c3_0"/>
    <junction id=":B5_12_0" type="internal" x="273.69" y="197.86" incLanes=":B5_0_0" intLanes=":B5_4_0 :B5_8_0 :B5_c0_0 :B5_c3_0"/>
    <junction id=":B5_13_0" type="internal" x="277.07" y="195.91" incLanes=":B5_2_0 C5B5_1" intLanes=":B5_4_0 :B5_5_0 :B5_6_0 :B5_7_0 :B5_10_0 :B5_11_0 :B5_c0_0 :B5_c1_0"/>
    <junction id=":B5_14_0" type="internal" x="280.70" y="195.33" incLanes=":B5_3_0" intLanes=":B5_7_0 :B5_11_0 :B5_c0_0 :B5_c1_0"/>
    <junction id=":B5_15_0" type="internal" x="273.28" y="197.63" incLanes=":B5_4_0" intLanes=":B5_0_0 :B5_1_0 :B5_2_0 :B5_7_0 :B5_8_0 :B5_11_0 :B5_c1_0 :B5_c3_0"/>
    <junction id=":B5_16_0" type="internal" x="282.02" y="191.89" incLanes=":B5_5_0 B4B5_1" intLanes=":B5_1_0 :B5_2_0 :B5_7_0 :B5_8_0 :B5_9_0 :B5_10_0 :B5_c1_0 :B5_c2_0"/>
    <junction id=":B5_17_0" type="internal" x="282.01" y="188.74" incLanes=":B5_6_0" intLanes=":B5_2_0 :B5_10_0 :B5_c1_0 :B5_c2_0"/>
    <junction id=":B5_18_0" type="internal" x="274.81" y="188.29" incLanes=":B5_8_0 A1B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_4_0 :B5_5_0 :B5_10_0 :B5_11_0 :B5_c2_0 :B5_c3_0"/>
    <junction id=":B5_19_0" type="internal" x="271.43" y="191.44" incLanes=":B5_9_0" intLanes=":B5_1_0 :B5_5_0 :B5_c2_0 :B5_c3_0"/>
    <junction id=":B5_20_0" type="internal" x="282.01" y="189.39" incLanes=":B5_10_0" intLanes=":B5_1_0 :B5_2_0 :B5_5_0 :B5_6_0 :B5_7_0 :B5_8_0 :B5_c1_0 :B5_c3_0"/>
    <junction id=":B5_21_0" type="internal" x="273.42" y="193.98" incLanes=":B5_11_0 B6B5_1" intLanes=":B5_1_0 :B5_2_0 :B5_3_0 :B5_4_0 :B5_7_0 :B5_8_0 :B5_c0_0 :B5_c3_0"/>
    <junction id=":B6_12_0" type="internal" x="383.69" y="197.86" incLanes=":B6_0_0" intLanes=":B6_4_0 :B6_8_0 :B6_c0_0 :B6_c3_0"/>
    <junction id=":B6_13_0" type="internal" x="377.99" y="192.59" incLanes=":B6_1_0" intLanes=":B6_4_0 :B6_5_0 :B6_8_0 :B6_9_0 :B6_10_0 :B6_11_0 :B6_c0_0 :B6_c2_0"/>
    <junction id=":B6_14_0" type="internal" x="387.33" y="197.29" incLanes=":B6_2_0 B5B6_1" intLanes=":B6_4_0 :B6_5_0 :B6_6_0 :B6_7_0 :B6_10_0 :B6_11_0 :B6_c0_0 :B6_c1_0"/>
    <junction id=":B6_15_0" type="internal" x="390.06" y="195.70" incLanes=":B6_3_0" intLanes=":B6_7_0 :B6_11_0 :B6_c0_0 :B6_c1_0"/>
    <junction id=":B6_16_0" type="internal" x="386.84" y="189.24" incLanes=":B6_5_0 A1B6_1" intLanes=":B6_1_0 :B6_2_0 :B6_7_0 :B6_8_0 :B6_9_0 :B6_10_0 :B6_c1_0 :B6_c2_0"/>
    <junction id=":B6_17_0" type="internal" x="382.43" y="187.89" incLanes=":B6_6_0" intLanes=":B6_2_0 :B6_10_0 :B6_c1_0 :B6_c2_0"/>
    <junction id=":B6_18_0" type="internal" x="389.49" y="196.03" incLanes=":B6_7_0" intLanes=":B6_2_0 :B6_3_0 :B6_4_0 :B6_5_0 :B6_10_0 :B6_11_0 :B6_c0_0 :B6_c2_0"/>
    <junction id=":B6_19_0" type="internal" x="381.22" y="190.89" incLanes=":B6_8_0 B1B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_4_0 :B6_5_0 :B6_10_0 :B6_11_0 :B6_c2_0 :B6_c3_0"/>
    <junction id=":B6_20_0" type="internal" x="377.99" y="193.06" incLanes=":B6_9_0" intLanes=":B6_1_0 :B6_5_0 :B6_c2_0 :B6_c3_0"/>
    <junction id=":B6_21_0" type="internal" x="381.38" y="195.02" incLanes=":B6_11_0 C6B6_1" intLanes=":B6_1_0 :B6_2_0 :B6_3_0 :B6_4_0 :B6_7_0 :B6_8_0 :B6_c0_0 :B6_c3_0"/>
    <junction id=":C1_12_0" type="internal" x="548.05" y="292.76" incLanes=":C1_0_0" intLanes=":C1_4_0 :C1_8_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_13_0" type="internal" x="552.04" y="286.74" incLanes=":C1_2_0 B1C1_1" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_14_0" type="internal" x="551.00" y="282.24" incLanes=":C1_3_0" intLanes=":C1_7_0 :C1_11_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_15_0" type="internal" x="547.48" y="292.43" incLanes=":C1_4_0" intLanes=":C1_0_0 :C1_1_0 :C1_2_0 :C1_7_0 :C1_8_0 :C1_11_0 :C1_c1_0 :C1_c3_0"/>
    <junction id=":C1_16_0" type="internal" x="547.80" y="282.70" incLanes=":C1_5_0 C2C1_1" intLanes=":C1_1_0 :C1_2_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_17_0" type="internal" x="544.30" y="280.99" incLanes=":C1_6_0" intLanes=":C1_2_0 :C1_10_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_18_0" type="internal" x="544.31" y="284.90" incLanes=":C1_8_0 D1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_19_0" type="internal" x="542.99" y="288.32" incLanes=":C1_9_0" intLanes=":C1_1_0 :C1_5_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_20_0" type="internal" x="544.71" y="280.75" incLanes=":C1_10_0" intLanes=":C1_1_0 :C1_2_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_c1_0 :C1_c3_0"/>
    <junction id=":C1_21_0" type="internal" x="545.31" y="291.19" incLanes=":C1_11_0 C6C1_1" intLanes=":C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_7_0 :C1_8_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C2_12_0" type="internal" x="432.99" y="478.10" incLanes=":C2_0_0" intLanes=":C2_4_0 :C2_8_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_13_0" type="internal" x="440.19" y="478.55" incLanes=":C2_2_0 B2C2_1" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_11_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_14_0" type="internal" x="443.57" y="475.40" incLanes=":C2_3_0" intLanes=":C2_7_0 :C2_11_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_15_0" type="internal" x="432.99" y="477.45" incLanes=":C2_4_0" intLanes=":C2_0_0 :C2_1_0 :C2_2_0 :C2_7_0 :C2_8_0 :C2_11_0 :C2_c1_0 :C2_c3_0"/>
    <junction id=":C2_16_0" type="internal" x="441.58" y="472.86" incLanes=":C2_5_0 C3C2_1" intLanes=":C2_1_0 :C2_2_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_17_0" type="internal" x="441.31" y="468.98" incLanes=":C2_6_0" intLanes=":C2_2_0 :C2_10_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_18_0" type="internal" x="437.93" y="470.93" incLanes=":C2_8_0 D2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_5_0 :C2_10_0 :C2_11_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_19_0" type="internal" x="434.30" y="471.51" incLanes=":C2_9_0" intLanes=":C2_1_0 :C2_5_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_20_0" type="internal" x="441.72" y="469.21" incLanes=":C2_10_0" intLanes=":C2_1_0 :C2_2_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_c1_0 :C2_c3_0"/>
    <junction id=":C2_21_0" type="internal" x="432.98" y="474.95" incLanes=":C2_11_0 C1C2_1" intLanes=":C2_1_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C3_12_0" type="internal" x="222.57" y="478.95" incLanes=":C3_0_0" intLanes=":C3_4_0 :C3_8_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C3_13_0" type="internal" x="215.51" y="470.81" incLanes=":C3_1_0" intLanes=":C3_4_0 :C3_5_0 :C3_8_0 :C3_9_0 :C3_10_0 :C3_11_0 :C3_c0_0 :C3_c2_0"/>
    <junction id=":C3_14_0" type="internal" x="223.78" y="475.95" incLanes=":C3_2_0 C4C3_1" intLanes=":C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_10_0 :C3_11_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_15_0" type="internal" x="227.01" y="473.78" incLanes=":C3_3_0" intLanes=":C3_7_0 :C3_11_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_16_0" type="internal" x="223.62" y="471.82" incLanes=":C3_5_0 D3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_7_0 :C3_8_0 :C3_9_0 :C3_10_0 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_17_0" type="internal" x="221.31" y="468.98" incLanes=":C3_6_0" intLanes=":C3_2_0 :C3_10_0 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_18_0" type="internal" x="227.01" y="474.25" incLanes=":C3_7_0" intLanes=":C3_2_0 :C3_3_0 :C3_4_0 :C3_5_0 :C3_10_0 :C3_11_0 :C3_c0_0 :C3_c2_0"/>
    <junction id=":C3_19_0" type="internal" x="217.67" y="469.55" incLanes=":C3_8_0 C2C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_5_0 :C3_10_0 :C3_11_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_20_0" type="internal" x="214.94" y="471.14" incLanes=":C3_9_0" intLanes=":C3_1_0 :C3_5_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_21_0" type="internal" x="218.16" y="477.60" incLanes=":C3_11_0 B3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_7_0 :C3_8_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C4_12_0" type="internal" x="109.00" y="289.34" incLanes=":C4_0_0" intLanes=":C4_4_0 :C4_8_0 :C4_c0_0 :C4_c3_0"/>
    <junction id=":C4_13_0" type="internal" x="112.52" y="279.15" incLanes=":C4_1_0" intLanes=":C4_4_0 :C4_5_0 :C4_8_0 :C4_9_0 :C4_10_0 :C4_11_0 :C4_c0_0 :C4_c2_0"/>
    <junction id=":C4_14_0" type="internal" x="112.20" y="288.88" incLanes=":C4_2_0 C5C4_1" intLanes=":C4_4_0 :C4_5_0 :C4_6_0 :C4_7_0 :C4_10_0 :C4_11_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_15_0" type="internal" x="115.70" y="290.59" incLanes=":C4_3_0" intLanes=":C4_7_0 :C4_11_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_16_0" type="internal" x="115.69" y="286.68" incLanes=":C4_5_0 D4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_7_0 :C4_8_0 :C4_9_0 :C4_10_0 :C4_c1_0 :C4_c2_0"/>
    <junction id=":C4_17_0" type="internal" x="117.01" y="283.26" incLanes=":C4_6_0" intLanes=":C4_2_0 :C4_10_0 :C4_c1_0 :C4_c2_0"/>
    <junction id=":C4_18_0" type="internal" x="115.29" y="290.83" incLanes=":C4_7_0" intLanes=":C4_2_0 :C4_3_0 :C4_4_0 :C4_5_0 :C4_10_0 :C4_11_0 :C4_c0_0 :C4_c2_0"/>
    <junction id=":C4_19_0" type="internal" x="114.69" y="280.39" incLanes=":C4_8_0 C3C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_4_0 :C4_5_0 :C4_10_0 :C4_11_0 :C4_c2_0 :C4_c3_0"/>
    <junction id=":C4_20_0" type="internal" x="111.95" y="278.82" incLanes=":C4_9_0" intLanes=":C4_1_0 :C4_5_0 :C4_c2_0 :C4_c3_0"/>
    <junction id=":C4_21_0" type="internal" x="107.96" y="284.84" incLanes=":C4_11_0 B4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_7_0 :C4_8_0 :C4_c0_0 :C4_c3_0"/>
    <junction id=":C5_12_0" type="internal" x="218.69" y="102.59" incLanes=":C5_0_0" intLanes=":C5_4_0 :C5_8_0 :C5_c0_0 :C5_c3_0"/>
    <junction id=":C5_13_0" type="internal" x="222.07" y="100.64" incLanes=":C5_2_0 D5C5_1" intLanes=":C5_4_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_10_0 :C5_11_0 :C5_c0_0 :C5_c1_0"/>
    <junction id=":C5_14_0" type="internal" x="225.70" y="100.06" incLanes=":C5_3_0" intLanes=":C5_7_0 :C5_11_0 :C5_c0_0 :C5_c1_0"/>
    <junction id=":C5_15_0" type="internal" x="218.28" y="102.36" incLanes=":C5_4_0" intLanes=":C5_0_0 :C5_1_0 :C5_2_0 :C5_7_0 :C5_8_0 :C5_11_0 :C5_c1_0 :C5_c3_0"/>
    <junction id=":C5_16_0" type="internal" x="227.02" y="96.62" incLanes=":C5_5_0 C4C5_1" intLanes=":C5_1_0 :C5_2_0 :C5_7_0 :C5_8_0 :C5_9_0 :C5_10_0 :C5_c1_0 :C5_c2_0"/>
    <junction id=":C5_17_0" type="internal" x="227.01" y="93.47" incLanes=":C5_6_0" intLanes=":C5_2_0 :C5_10_0 :C5_c1_0 :C5_c2_0"/>
    <junction id=":C5_18_0" type="internal" x="219.81" y="93.02" incLanes=":C5_8_0 B5C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_4_0 :C5_5_0 :C5_10_0 :C5_11_0 :C5_c2_0 :C5_c3_0"/>
    <junction id=":C5_19_0" type="internal" x="216.43" y="96.17" incLanes=":C5_9_0" intLanes=":C5_1_0 :C5_5_0 :C5_c2_0 :C5_c3_0"/>
    <junction id=":C5_20_0" type="internal" x="227.01" y="94.12" incLanes=":C5_10_0" intLanes=":C5_1_0 :C5_2_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_8_0 :C5_c1_0 :C5_c3_0"/>
    <junction id=":C5_21_0" type="internal" x="218.42" y="98.71" incLanes=":C5_11_0 C6C5_1" intLanes=":C5_1_0 :C5_2_0 :C5_3_0 :C5_4_0 :C5_7_0 :C5_8_0 :C5_c0_0 :C5_c3_0"/>
    <junction id=":C6_12_0" type="internal" x="438.69" y="102.59" incLanes=":C6_0_0" intLanes=":C6_4_0 :C6_8_0 :C6_c0_0 :C6_c3_0"/>
    <junction id=":C6_13_0" type="internal" x="432.99" y="97.32" incLanes=":C6_1_0" intLanes=":C6_4_0 :C6_5_0 :C6_8_0 :C6_9_0 :C6_10_0 :C6_11_0 :C6_c0_0 :C6_c2_0"/>
    <junction id=":C6_14_0" type="internal" x="442.33" y="102.02" incLanes=":C6_2_0 C5C6_1" intLanes=":C6_4_0 :C6_5_0 :C6_6_0 :C6_7_0 :C6_10_0 :C6_11_0 :C6_c0_0 :C6_c1_0"/>
    <junction id=":C6_15_0" type="internal" x="445.06" y="100.43" incLanes=":C6_3_0" intLanes=":C6_7_0 :C6_11_0 :C6_c0_0 :C6_c1_0"/>
    <junction id=":C6_16_0" type="internal" x="441.84" y="93.97" incLanes=":C6_5_0 B6C6_1" intLanes=":C6_1_0 :C6_2_0 :C6_7_0 :C6_8_0 :C6_9_0 :C6_10_0 :C6_c1_0 :C6_c2_0"/>
    <junction id=":C6_17_0" type="internal" x="437.43" y="92.62" incLanes=":C6_6_0" intLanes=":C6_2_0 :C6_10_0 :C6_c1_0 :C6_c2_0"/>
    <junction id=":C6_18_0" type="internal" x="444.49" y="100.76" incLanes=":C6_7_0" intLanes=":C6_2_0 :C6_3_0 :C6_4_0 :C6_5_0 :C6_10_0 :C6_11_0 :C6_c0_0 :C6_c2_0"/>
    <junction id=":C6_19_0" type="internal" x="436.22" y="95.62" incLanes=":C6_8_0 C1C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_4_0 :C6_5_0 :C6_10_0 :C6_11_0 :C6_c2_0 :C6_c3_0"/>
    <junction id=":C6_20_0" type="internal" x="432.99" y="97.79" incLanes=":C6_9_0" intLanes=":C6_1_0 :C6_5_0 :C6_c2_0 :C6_c3_0"/>
    <junction id=":C6_21_0" type="internal" x="436.38" y="99.74" incLanes=":C6_11_0 D6C6_1" intLanes=":C6_1_0 :C6_2_0 :C6_3_0 :C6_4_0 :C6_7_0 :C6_8_0 :C6_c0_0 :C6_c3_0"/>
    <junction id=":D1_6_0" type="internal" x="657.48" y="292.43" incLanes=":D1_0_0" intLanes=":D1_3_0 :D1_c0_0 :D1_c2_0"/>
    <junction id=":D1_7_0" type="internal" x="657.80" y="282.70" incLanes=":D1_1_0 D2D1_1" intLanes=":D1_3_0 :D1_4_0 :D1_5_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_8_0" type="internal" x="654.30" y="280.99" incLanes=":D1_2_0" intLanes=":D1_5_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_9_0" type="internal" x="657.42" y="292.39" incLanes=":D1_3_0" intLanes=":D1_0_0 :D1_1_0 :D1_5_0 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_10_0" type="internal" x="652.99" y="288.32" incLanes=":D1_4_0" intLanes=":D1_1_0 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_11_0" type="internal" x="654.71" y="280.75" incLanes=":D1_5_0" intLanes=":D1_1_0 :D1_2_0 :D1_3_0 :D1_c0_0 :D1_c2_0"/>
    <junction id=":D2_6_0" type="internal" x="487.99" y="572.72" incLanes=":D2_0_0" intLanes=":D2_3_0 :D2_c0_0 :D2_c2_0"/>
    <junction id=":D2_7_0" type="internal" x="496.58" y="568.13" incLanes=":D2_1_0 D3D2_1" intLanes=":D2_3_0 :D2_4_0 :D2_5_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_8_0" type="internal" x="496.31" y="564.25" incLanes=":D2_2_0" intLanes=":D2_5_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_9_0" type="internal" x="487.99" y="572.65" incLanes=":D2_3_0" intLanes=":D2_0_0 :D2_1_0 :D2_5_0 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_10_0" type="internal" x="489.30" y="566.78" incLanes=":D2_4_0" intLanes=":D2_1_0 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_11_0" type="internal" x="496.72" y="564.48" incLanes=":D2_5_0" intLanes=":D2_1_0 :D2_2_0 :D2_3_0 :D2_c0_0 :D2_c2_0"/>
    <junction id=":D3_6_0" type="internal" x="160.51" y="566.08" incLanes=":D3_0_0" intLanes=":D3_3_0 :D3_c0_0 :D3_c2_0"/>
    <junction id=":D3_7_0" type="internal" x="168.78" y="571.22" incLanes=":D3_1_0 D4D3_1" intLanes=":D3_3_0 :D3_4_0 :D3_5_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_8_0" type="internal" x="172.01" y="569.05" incLanes=":D3_2_0" intLanes=":D3_5_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_9_0" type="internal" x="160.57" y="566.05" incLanes=":D3_3_0" intLanes=":D3_0_0 :D3_1_0 :D3_5_0 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_10_0" type="internal" x="166.31" y="564.25" incLanes=":D3_4_0" intLanes=":D3_1_0 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_11_0" type="internal" x="172.01" y="569.52" incLanes=":D3_5_0" intLanes=":D3_1_0 :D3_2_0 :D3_3_0 :D3_c0_0 :D3_c2_0"/>
    <junction id=":D4_6_0" type="internal" x="2.52" y="279.15" incLanes=":D4_0_0" intLanes=":D4_3_0 :D4_c0_0 :D4_c2_0"/>
    <junction id=":D4_7_0" type="internal" x="2.20" y="288.88" incLanes=":D4_1_0 D5D4_1" intLanes=":D4_3_0 :D4_4_0 :D4_5_0 :D4_c0_0 :D4_c1_0"/>
    <junction id=":D4_8_0" type="internal" x="5.70" y="290.59" incLanes=":D4_2_0" intLanes=":D4_5_0 :D4_c0_0 :D4_c1_0"/>
    <junction id=":D4_9_0" type="internal" x="2.58" y="279.19" incLanes=":D4_3_0" intLanes=":D4_0_0 :D4_1_0 :D4_5_0 :D4_c1_0 :D4_c2_0"/>
    <junction id=":D4_10_0" type="internal" x="7.01" y="283.26" incLanes=":D4_4_0" intLanes=":D4_1_0 :D4_c1_0 :D4_c2_0"/>
    <junction id=":D4_11_0" type="internal" x="5.29" y="290.83" incLanes=":D4_5_0" intLanes=":D4_1_0 :D4_2_0 :D4_3_0 :D4_c0_0 :D4_c2_0"/>
    <junction id=":D5_6_0" type="internal" x="163.69" y="7.33" incLanes=":D5_0_0" intLanes=":D5_3_0 :D5_c0_0 :D5_c2_0"/>
    <junction id=":D5_7_0" type="internal" x="172.01" y="-1.07" incLanes=":D5_1_0" intLanes=":D5_3_0 :D5_4_0 :D5_5_0 :D5_c0_0 :D5_c1_0"/>
    <junction id=":D5_8_0" type="internal" x="170.70" y="4.80" incLanes=":D5_2_0" intLanes=":D5_5_0 :D5_c0_0 :D5_c1_0"/>
    <junction id=":D5_9_0" type="internal" x="163.28" y="7.10" incLanes=":D5_3_0" intLanes=":D5_0_0 :D5_1_0 :D5_5_0 :D5_c1_0 :D5_c2_0"/>
    <junction id=":D5_10_0" type="internal" x="172.01" y="-1.14" incLanes=":D5_4_0" intLanes=":D5_1_0 :D5_c1_0 :D5_c2_0"/>
    <junction id=":D5_11_0" type="internal" x="163.42" y="3.45" incLanes=":D5_5_0 D6D5_1" intLanes=":D5_1_0 :D5_2_0 :D5_3_0 :D5_c0_0 :D5_c2_0"/>
    <junction id=":D6_6_0" type="internal" x="493.69" y="7.33" incLanes=":D6_0_0" intLanes=":D6_3_0 :D6_c0_0 :D6_c2_0"/>
    <junction id=":D6_7_0" type="internal" x="487.99" y="2.06" incLanes=":D6_1_0" intLanes=":D6_3_0 :D6_4_0 :D6_5_0 :D6_c0_0 :D6_c1_0"/>
    <junction id=":D6_8_0" type="internal" x="499.49" y="5.50" incLanes=":D6_2_0" intLanes=":D6_5_0 :D6_c0_0 :D6_c1_0"/>
    <junction id=":D6_9_0" type="internal" x="491.22" y="0.36" incLanes=":D6_3_0 D1D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_5_0 :D6_c1_0 :D6_c2_0"/>
    <junction id=":D6_10_0" type="internal" x="487.99" y="2.53" incLanes=":D6_4_0" intLanes=":D6_1_0 :D6_c1_0 :D6_c2_0"/>
    <junction id=":D6_11_0" type="internal" x="499.43" y="5.53" incLanes=":D6_5_0" intLanes=":D6_1_0 :D6_2_0 :D6_3_0 :D6_c0_0 :D6_c2_0"/>

    <connection from="A1B1" to="B1B6" fromLane="1" toLane="1" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="A1B2" to="B2B1" fromLane="1" toLane="1" via=":B2_6_0" tl="B2" linkIndex="6" dir="r" state="o"/>
    <connection from="A1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="s" state="o"/>
    <connection from="A1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="A1B3" to="B3B2" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="o"/>
    <connection from="A1B3" to="B3C3" fromLane="1" toLane="1" via=":B3_4_0" tl="B3" linkIndex="4" dir="s" state="o"/>
    <connection from="A1B3" to="B3B4" fromLane="1" toLane="1" via=":B3_5_0" tl="B3" linkIndex="5" dir="l" state="o"/>
    <connection from="A1B4" to="B4B3" fromLane="1" toLane="1" via=":B4_3_0" tl="B4" linkIndex="3" dir="r" state="o"/>
    <connection from="A1B4" to="B4C4" fromLane="1" toLane="1" via=":B4_4_0" tl="B4" linkIndex="4" dir="s" state="o"/>
    <connection from="A1B4" to="B4B5" fromLane="1" toLane="1" via=":B4_5_0" tl="B4" linkIndex="5" dir="l" state="o"/>
    <connection from="A1B5" to="B5B4" fromLane="1" toLane="1" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="o"/>
    <connection from="A1B5" to="B5C5" fromLane="1" toLane="1" via=":B5_1_0" tl="B5" linkIndex="1" dir="s" state="o"/>
    <connection from="A1B5" to="B5B6" fromLane="1" toLane="1" via=":B5_2_0" tl="B5" linkIndex="2" dir="l" state="o"/>
    <connection from="A1B6" to="B6B5" fromLane="1" toLane="1" via=":B6_9_0" tl="B6" linkIndex="9" dir="r" state="o"/>
    <connection from="A1B6" to="B6C6" fromLane="1" toLane="1" via=":B6_10_0" tl="B6" linkIndex="10" dir="s" state="o"/>
    <connection from="A1B6" to="B6B1" fromLane="1" toLane="1" via=":B6_11_0" tl="B6" linkIndex="11" dir="l" state="o"/>
    <connection from="B1A1" to="A1B2" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="r" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="1" toLane="1" via=":A1_6_0" tl="A1" linkIndex="6" dir="R" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="1" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="o"/>
    <connection from="B1A1" to="A1B5" fromLane="1" toLane="1" via=":A1_8_0" tl="A1" linkIndex="8" dir="L" state="o"/>
    <connection from="B1A1" to="A1B6" fromLane="1" toLane="1" via=":A1_9_0" tl="A1" linkIndex="9" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="L" state="o"/>
    <connection from="B1B2" to="B2A1" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B6" to="B6A1" fromLane="1" toLane="1" via=":B6_0_0" tl="B6" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B6" to="B6B5" fromLane="1" toLane="1" via=":B6_1_0" tl="B6" linkIndex="1" dir="R" state="o"/>
    <connection from="B1B6" to="B6C6" fromLane="1" toLane="1" via=":B6_2_0" tl="B6" linkIndex="2" dir="l" state="o"/>
    <connection from="B1C1" to="C1C6" fromLane="1" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="B2A1" to="A1B3" fromLane="1" toLane="1" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2A1" to="A1B4" fromLane="1" toLane="1" via=":A1_1_0" tl="A1" linkIndex="1" dir="R" state="o"/>
    <connection from="B2A1" to="A1B5" fromLane="1" toLane="1" via=":A1_2_0" tl="A1" linkIndex="2" dir="s" state="o"/>
    <connection from="B2A1" to="A1B6" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="L" state="o"/>
    <connection from="B2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="o"/>
    <connection from="B2B1" to="B1B6" fromLane="1" toLane="1" via=":B1_10_0" tl="B1" linkIndex="10" dir="R" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_1_0" tl="B3" linkIndex="1" dir="L" state="o"/>
    <connection from="B2B3" to="B3A1" fromLane="1" toLane="1" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="B3A1" to="A1B4" fromLane="1" toLane="1" via=":A1_25_0" tl="A1" linkIndex="25" dir="r" state="o"/>
    <connection from="B3A1" to="A1B5" fromLane="1" toLane="1" via=":A1_26_0" tl="A1" linkIndex="26" dir="R" state="o"/>
    <connection from="B3A1" to="A1B6" fromLane="1" toLane="1" via=":A1_27_0" tl="A1" linkIndex="27" dir="s" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="1" via=":A1_28_0" tl="A1" linkIndex="28" dir="L" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="1" toLane="1" via=":A1_29_0" tl="A1" linkIndex="29" dir="l" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="1" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_10_0" tl="B2" linkIndex="10" dir="R" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="1" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_1_0" tl="B4" linkIndex="1" dir="L" state="o"/>
    <connection from="B3B4" to="B4A1" fromLane="1" toLane="1" via=":B4_2_0" tl="B4" linkIndex="2" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_4_0" tl="C3" linkIndex="4" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_5_0" tl="C3" linkIndex="5" dir="l" state="o"/>
    <connection from="B4A1" to="A1B5" fromLane="1" toLane="1" via=":A1_20_0" tl="A1" linkIndex="20" dir="r" state="o"/>
    <connection from="B4A1" to="A1B6" fromLane="1" toLane="1" via=":A1_21_0" tl="A1" linkIndex="21" dir="R" state="o"/>
    <connection from="B4A1" to="A1B1" fromLane="1" toLane="1" via=":A1_22_0" tl="A1" linkIndex="22" dir="s" state="o"/>
    <connection from="B4A1" to="A1B2" fromLane="1" toLane="1" via=":A1_23_0" tl="A1" linkIndex="23" dir="L" state="o"/>
    <connection from="B4A1" to="A1B3" fromLane="1" toLane="1" via=":A1_24_0" tl="A1" linkIndex="24" dir="l" state="o"/>
    <connection from="B4B3" to="B3A1" fromLane="1" toLane="1" via=":B3_6_0" tl="B3" linkIndex="6" dir="r" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_7_0" tl="B3" linkIndex="7" dir="R" state="o"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_8_0" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="B4B5" to="B5C5" fromLane="1" toLane="1" via=":B5_9_0" tl="B5" linkIndex="9" dir="r" state="o"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1" via=":B5_10_0" tl="B5" linkIndex="10" dir="L" state="o"/>
    <connection from="B4B5" to="B5A1" fromLane="1" toLane="1" via=":B5_11_0" tl="B5" linkIndex="11" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_3_0" tl="C4" linkIndex="3" dir="r" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_4_0" tl="C4" linkIndex="4" dir="s" state="o"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_5_0" tl="C4" linkIndex="5" dir="l" state="o"/>
    <connection from="B5A1" to="A1B6" fromLane="1" toLane="1" via=":A1_15_0" tl="A1" linkIndex="15" dir="r" state="o"/>
    <connection from="B5A1" to="A1B1" fromLane="1" toLane="1" via=":A1_16_0" tl="A1" linkIndex="16" dir="R" state="o"/>
    <connection from="B5A1" to="A1B2" fromLane="1" toLane="1" via=":A1_17_0" tl="A1" linkIndex="17" dir="s" state="o"/>
    <connection from="B5A1" to="A1B3" fromLane="1" toLane="1" via=":A1_18_0" tl="A1" linkIndex="18" dir="L" state="o"/>
    <connection from="B5A1" to="A1B4" fromLane="1" toLane="1" via=":A1_19_0" tl="A1" linkIndex="19" dir="l" state="o"/>
    <connection from="B5B4" to="B4A1" fromLane="1" toLane="1" via=":B4_6_0" tl="B4" linkIndex="6" dir="r" state="o"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_7_0" tl="B4" linkIndex="7" dir="R" state="o"/>
    <connection from="B5B4" to="B4C4" fromLane="1" toLane="1" via=":B4_8_0" tl="B4" linkIndex="8" dir="l" state="o"/>
    <connection from="B5B6" to="B6C6" fromLane="1" toLane="1" via=":B6_6_0" tl="B6" linkIndex="6" dir="r" state="o"/>
    <connection from="B5B6" to="B6B1" fromLane="1" toLane="1" via=":B6_7_0" tl="B6" linkIndex="7" dir="L" state="o"/>
    <connection from="B5B6" to="B6A1" fromLane="1" toLane="1" via=":B6_8_0" tl="B6" linkIndex="8" dir="l" state="o"/>
    <connection from="B5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="o"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_1_0" tl="C5" linkIndex="1" dir="s" state="o"/>
    <connection from="B5C5" to="C5C6" fromLane="1" toLane="1" via=":C5_2_0" tl="C5" linkIndex="2" dir="l" state="o"/>
    <connection from="B6A1" to="A1B1" fromLane="1" toLane="1" via=":A1_10_0" tl="A1" linkIndex="10" dir="r" state="o"/>
    <connection from="B6A1" to="A1B2" fromLane="1" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="R" state="o"/>
    <connection from="B6A1" to="A1B3" fromLane="1" toLane="1" via=":A1_12_0" tl="A1" linkIndex="12" dir="s" state="o"/>
    <connection from="B6A1" to="A1B4" fromLane="1" toLane="1" via=":A1_13_0" tl="A1" linkIndex="13" dir="L" state="o"/>
    <connection from="B6A1" to="A1B5" fromLane="1" toLane="1" via=":A1_14_0" tl="A1" linkIndex="14" dir="l" state="o"/>
    <connection from="B6B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="o"/>
    <connection from="B6B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="L" state="o"/>
    <connection from="B6B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="B6B5" to="B5A1" fromLane="1" toLane="1" via=":B5_3_0" tl="B5" linkIndex="3" dir="r" state="o"/>
    <connection from="B6B5" to="B5B4" fromLane="1" toLane="1" via=":B5_4_0" tl="B5" linkIndex="4" dir="R" state="o"/>
    <connection from="B6B5" to="B5C5" fromLane="1" toLane="1" via=":B5_5_0" tl="B5" linkIndex="5" dir="l" state="o"/>
    <connection from="B6C6" to="C6C5" fromLane="1" toLane="1" via=":C6_9_0" tl="C6" linkIndex="9" dir="r" state="o"/>
    <connection from="B6C6" to="C6D6" fromLane="1" toLane="1" via=":C6_10_0" tl="C6" linkIndex="10" dir="s" state="o"/>
    <connection from="B6C6" to="C6C1" fromLane="1" toLane="1" via=":C6_11_0" tl="C6" linkIndex="11" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="C1B1" to="B1B6" fromLane="1" toLane="1" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="L" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="l" state="o"/>
    <connection from="C1C6" to="C6B6" fromLane="1" toLane="1" via=":C6_0_0" tl="C6" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C6" to="C6C5" fromLane="1" toLane="1" via=":C6_1_0" tl="C6" linkIndex="1" dir="R" state="o"/>
    <connection from="C1C6" to="C6D6" fromLane="1" toLane="1" via=":C6_2_0" tl="C6" linkIndex="2" dir="l" state="o"/>
    <connection from="C1D1" to="D1D6" fromLane="1" toLane="1" via=":D1_2_0" tl="D1" linkIndex="2" dir="r" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="o"/>
    <connection from="C2B2" to="B2A1" fromLane="1" toLane="1" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_2_0" tl="B2" linkIndex="2" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="r" state="o"/>
    <connection from="C2C1" to="C1C6" fromLane="1" toLane="1" via=":C1_10_0" tl="C1" linkIndex="10" dir="R" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_1_0" tl="C3" linkIndex="1" dir="L" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_2_0" tl="D2" linkIndex="2" dir="r" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_9_0" tl="B3" linkIndex="9" dir="r" state="o"/>
    <connection from="C3B3" to="B3A1" fromLane="1" toLane="1" via=":B3_10_0" tl="B3" linkIndex="10" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_10_0" tl="C2" linkIndex="10" dir="R" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="1" toLane="1" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_1_0" tl="C4" linkIndex="1" dir="L" state="o"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_2_0" tl="C4" linkIndex="2" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_2_0" tl="D3" linkIndex="2" dir="r" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_3_0" tl="D3" linkIndex="3" dir="l" state="o"/>
    <connection from="C4B4" to="B4B5" fromLane="1" toLane="1" via=":B4_9_0" tl="B4" linkIndex="9" dir="r" state="o"/>
    <connection from="C4B4" to="B4A1" fromLane="1" toLane="1" via=":B4_10_0" tl="B4" linkIndex="10" dir="s" state="o"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_11_0" tl="B4" linkIndex="11" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="1" toLane="1" via=":C3_6_0" tl="C3" linkIndex="6" dir="r" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_7_0" tl="C3" linkIndex="7" dir="R" state="o"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="l" state="o"/>
    <connection from="C4C5" to="C5D5" fromLane="1" toLane="1" via=":C5_9_0" tl="C5" linkIndex="9" dir="r" state="o"/>
    <connection from="C4C5" to="C5C6" fromLane="1" toLane="1" via=":C5_10_0" tl="C5" linkIndex="10" dir="L" state="o"/>
    <connection from="C4C5" to="C5B5" fromLane="1" toLane="1" via=":C5_11_0" tl="C5" linkIndex="11" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_2_0" tl="D4" linkIndex="2" dir="r" state="o"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_3_0" tl="D4" linkIndex="3" dir="l" state="o"/>
    <connection from="C5B5" to="B5B6" fromLane="1" toLane="1" via=":B5_6_0" tl="B5" linkIndex="6" dir="r" state="o"/>
    <connection from="C5B5" to="B5A1" fromLane="1" toLane="1" via=":B5_7_0" tl="B5" linkIndex="7" dir="s" state="o"/>
    <connection from="C5B5" to="B5B4" fromLane="1" toLane="1" via=":B5_8_0" tl="B5" linkIndex="8" dir="l" state="o"/>
    <connection from="C5C4" to="C4B4" fromLane="1" toLane="1" via=":C4_6_0" tl="C4" linkIndex="6" dir="r" state="o"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_7_0" tl="C4" linkIndex="7" dir="R" state="o"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1" via=":C4_8_0" tl="C4" linkIndex="8" dir="l" state="o"/>
    <connection from="C5C6" to="C6D6" fromLane="1" toLane="1" via=":C6_6_0" tl="C6" linkIndex="6" dir="r" state="o"/>
    <connection from="C5C6" to="C6C1" fromLane="1" toLane="1" via=":C6_7_0" tl="C6" linkIndex="7" dir="L" state="o"/>
    <connection from="C5C6" to="C6B6" fromLane="1" toLane="1" via=":C6_8_0" tl="C6" linkIndex="8" dir="l" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_0_0" tl="D5" linkIndex="0" dir="r" state="o"/>
    <connection from="C5D5" to="D5D6" fromLane="1" toLane="1" via=":D5_1_0" tl="D5" linkIndex="1" dir="l" state="o"/>
    <connection from="C6B6" to="B6B1" fromLane="1" toLane="1" via=":B6_3_0" tl="B6" linkIndex="3" dir="r" state="o"/>
    <connection from="C6B6" to="B6A1" fromLane="1" toLane="1" via=":B6_4_0" tl="B6" linkIndex="4" dir="s" state="o"/>
    <connection from="C6B6" to="B6B5" fromLane="1" toLane="1" via=":B6_5_0" tl="B6" linkIndex="5" dir="l" state="o"/>
    <connection from="C6C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="r" state="o"/>
    <connection from="C6C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="L" state="o"/>
    <connection from="C6C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="l" state="o"/>
    <connection from="C6C5" to="C5B5" fromLane="1" toLane="1" via=":C5_3_0" tl="C5" linkIndex="3" dir="r" state="o"/>
    <connection from="C6C5" to="C5C4" fromLane="1" toLane="1" via=":C5_4_0" tl="C5" linkIndex="4" dir="R" state="o"/>
    <connection from="C6C5" to="C5D5" fromLane="1" toLane="1" via=":C5_5_0" tl="C5" linkIndex="5" dir="l" state="o"/>
    <connection from="C6D6" to="D6D5" fromLane="1" toLane="1" via=":D6_4_0" tl="D6" linkIndex="4" dir="r" state="o"/>
    <connection from="C6D6" to="D6D1" fromLane="1" toLane="1" via=":D6_5_0" tl="D6" linkIndex="5" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="D1C1" to="C1C6" fromLane="1" toLane="1" via=":C1_2_0" tl="C1" linkIndex="2" dir="l" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_0_0" tl="D2" linkIndex="0" dir="L" state="o"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_1_0" tl="D2" linkIndex="1" dir="l" state="o"/>
    <connection from="D1D6" to="D6C6" fromLane="1" toLane="1" via=":D6_0_0" tl="D6" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D6" to="D6D5" fromLane="1" toLane="1" via=":D6_1_0" tl="D6" linkIndex="1" dir="R" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_2_0" tl="C2" linkIndex="2" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="1" toLane="1" via=":D1_4_0" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="D2D1" to="D1D6" fromLane="1" toLane="1" via=":D1_5_0" tl="D1" linkIndex="5" dir="R" state="o"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_0_0" tl="D3" linkIndex="0" dir="L" state="o"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_1_0" tl="D3" linkIndex="1" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_10_0" tl="C3" linkIndex="10" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="1" toLane="1" via=":D2_4_0" tl="D2" linkIndex="4" dir="r" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_5_0" tl="D2" linkIndex="5" dir="R" state="o"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_0_0" tl="D4" linkIndex="0" dir="L" state="o"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_1_0" tl="D4" linkIndex="1" dir="l" state="o"/>
    <connection from="D4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_9_0" tl="C4" linkIndex="9" dir="r" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_10_0" tl="C4" linkIndex="10" dir="s" state="o"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_11_0" tl="C4" linkIndex="11" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="1" toLane="1" via=":D3_4_0" tl="D3" linkIndex="4" dir="r" state="o"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_5_0" tl="D3" linkIndex="5" dir="R" state="o"/>
    <connection from="D4D5" to="D5D6" fromLane="1" toLane="1" via=":D5_4_0" tl="D5" linkIndex="4" dir="L" state="o"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1" via=":D5_5_0" tl="D5" linkIndex="5" dir="l" state="o"/>
    <connection from="D5C5" to="C5C6" fromLane="1" toLane="1" via=":C5_6_0" tl="C5" linkIndex="6" dir="r" state="o"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_7_0" tl="C5" linkIndex="7" dir="s" state="o"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_8_0" tl="C5" linkIndex="8" dir="l" state="o"/>
    <connection from="D5D4" to="D4C4" fromLane="1" toLane="1" via=":D4_4_0" tl="D4" linkIndex="4" dir="r" state="o"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_5_0" tl="D4" linkIndex="5" dir="R" state="o"/>
    <connection from="D5D6" to="D6D1" fromLane="1" toLane="1" via=":D6_2_0" tl="D6" linkIndex="2" dir="L" state="o"/>
    <connection from="D5D6" to="D6C6" fromLane="1" toLane="1" via=":D6_3_0" tl="D6" linkIndex="3" dir="l" state="o"/>
    <connection from="D6C6" to="C6C1" fromLane="1" toLane="1" via=":C6_3_0" tl="C6" linkIndex="3" dir="r" state="o"/>
    <connection from="D6C6" to="C6B6" fromLane="1" toLane="1" via=":C6_4_0" tl="C6" linkIndex="4" dir="s" state="o"/>
    <connection from="D6C6" to="C6C5" fromLane="1" toLane="1" via=":C6_5_0" tl="C6" linkIndex="5" dir="l" state="o"/>
    <connection from="D6D1" to="D1D2" fromLane="1" toLane="1" via=":D1_0_0" tl="D1" linkIndex="0" dir="L" state="o"/>
    <connection from="D6D1" to="D1C1" fromLane="1" toLane="1" via=":D1_1_0" tl="D1" linkIndex="1" dir="l" state="o"/>
    <connection from="D6D5" to="D5C5" fromLane="1" toLane="1" via=":D5_2_0" tl="D5" linkIndex="2" dir="r" state="o"/>
    <connection from="D6D5" to="D5D4" fromLane="1" toLane="1" via=":D5_3_0" tl="D5" linkIndex="3" dir="R" state="o"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="1" via=":A1_30_0" dir="r" state="m"/>
    <connection from=":A1_30" to="A1B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="1" via=":A1_31_0" dir="R" state="m"/>
    <connection from=":A1_31" to="A1B4" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":A1_2" to="A1B5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B6" fromLane="0" toLane="1" via=":A1_32_0" dir="L" state="m"/>
    <connection from=":A1_32" to="A1B6" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="1" via=":A1_33_0" dir="l" state="m"/>
    <connection from=":A1_33" to="A1B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_5" to="A1B2" fromLane="0" toLane="1" via=":A1_34_0" dir="r" state="m"/>
    <connection from=":A1_34" to="A1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_6" to="A1B3" fromLane="0" toLane="1" via=":A1_35_0" dir="R" state="m"/>
    <connection from=":A1_35" to="A1B3" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":A1_7" to="A1B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_8" to="A1B5" fromLane="0" toLane="1" via=":A1_36_0" dir="L" state="m"/>
    <connection from=":A1_36" to="A1B5" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":A1_9" to="A1B6" fromLane="0" toLane="1" via=":A1_37_0" dir="l" state="m"/>
    <connection from=":A1_37" to="A1B6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="1" via=":A1_38_0" dir="r" state="m"/>
    <connection from=":A1_38" to="A1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_11" to="A1B2" fromLane="0" toLane="1" via=":A1_39_0" dir="R" state="m"/>
    <connection from=":A1_39" to="A1B2" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":A1_12" to="A1B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B4" fromLane="0" toLane="1" via=":A1_40_0" dir="L" state="m"/>
    <connection from=":A1_40" to="A1B4" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":A1_14" to="A1B5" fromLane="0" toLane="1" via=":A1_41_0" dir="l" state="m"/>
    <connection from=":A1_41" to="A1B5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_15" to="A1B6" fromLane="0" toLane="1" via=":A1_42_0" dir="r" state="m"/>
    <connection from=":A1_42" to="A1B6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="1" via=":A1_43_0" dir="R" state="m"/>
    <connection from=":A1_43" to="A1B1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":A1_17" to="A1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_18" to="A1B3" fromLane="0" toLane="1" via=":A1_44_0" dir="L" state="m"/>
    <connection from=":A1_44" to="A1B3" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":A1_19" to="A1B4" fromLane="0" toLane="1" via=":A1_45_0" dir="l" state="m"/>
    <connection from=":A1_45" to="A1B4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_20" to="A1B5" fromLane="0" toLane="1" via=":A1_46_0" dir="r" state="m"/>
    <connection from=":A1_46" to="A1B5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_21" to="A1B6" fromLane="0" toLane="1" via=":A1_47_0" dir="R" state="m"/>
    <connection from=":A1_47" to="A1B6" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":A1_22" to="A1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_23" to="A1B2" fromLane="0" toLane="1" via=":A1_48_0" dir="L" state="m"/>
    <connection from=":A1_48" to="A1B2" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":A1_24" to="A1B3" fromLane="0" toLane="1" via=":A1_49_0" dir="l" state="m"/>
    <connection from=":A1_49" to="A1B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_25" to="A1B4" fromLane="0" toLane="1" via=":A1_50_0" dir="r" state="m"/>
    <connection from=":A1_50" to="A1B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_26" to="A1B5" fromLane="0" toLane="1" via=":A1_51_0" dir="R" state="m"/>
    <connection from=":A1_51" to="A1B5" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":A1_27" to="A1B6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_28" to="A1B1" fromLane="0" toLane="1" via=":A1_52_0" dir="L" state="m"/>
    <connection from=":A1_52" to="A1B1" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":A1_29" to="A1B2" fromLane="0" toLane="1" via=":A1_53_0" dir="l" state="m"/>
    <connection from=":A1_53" to="A1B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="1" via=":B1_12_0" dir="r" state="m"/>
    <connection from=":B1_12" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1B6" fromLane="0" toLane="1" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1B6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_14_0" dir="r" state="m"/>
    <connection from=":B1_14" to="B1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" via=":B1_15_0" dir="L" state="m"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_6" to="B1B6" fromLane="0" toLane="1" via=":B1_17_0" dir="r" state="m"/>
    <connection from=":B1_17" to="B1B6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_7" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_8" to="B1B2" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_9" to="B1A1" fromLane="0" toLane="1" via=":B1_19_0" dir="r" state="m"/>
    <connection from=":B1_19" to="B1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_10" to="B1B6" fromLane="0" toLane="1" via=":B1_20_0" dir="R" state="m"/>
    <connection from=":B1_20" to="B1B6" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":B1_11" to="B1C1" fromLane="0" toLane="1" via=":B1_21_0" dir="l" state="m"/>
    <connection from=":B1_21" to="B1C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="1" via=":B2_12_0" dir="r" state="m"/>
    <connection from=":B2_12" to="B2B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="1" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_14_0" dir="r" state="m"/>
    <connection from=":B2_14" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" via=":B2_15_0" dir="L" state="m"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":B2_5" to="B2A1" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="1" via=":B2_17_0" dir="r" state="m"/>
    <connection from=":B2_17" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_7" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_8" to="B2B3" fromLane="0" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_9" to="B2A1" fromLane="0" toLane="1" via=":B2_19_0" dir="r" state="m"/>
    <connection from=":B2_19" to="B2A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_10" to="B2B1" fromLane="0" toLane="1" via=":B2_20_0" dir="R" state="m"/>
    <connection from=":B2_20" to="B2B1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":B2_11" to="B2C2" fromLane="0" toLane="1" via=":B2_21_0" dir="l" state="m"/>
    <connection from=":B2_21" to="B2C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="1" via=":B3_12_0" dir="r" state="m"/>
    <connection from=":B3_12" to="B3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="1" via=":B3_13_0" dir="L" state="m"/>
    <connection from=":B3_13" to="B3B4" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="1" via=":B3_14_0" dir="l" state="m"/>
    <connection from=":B3_14" to="B3A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="1" via=":B3_15_0" dir="r" state="m"/>
    <connection from=":B3_15" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_4" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_5" to="B3B4" fromLane="0" toLane="1" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3B4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_6" to="B3A1" fromLane="0" toLane="1" via=":B3_17_0" dir="r" state="m"/>
    <connection from=":B3_17" to="B3A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" via=":B3_18_0" dir="R" state="m"/>
    <connection from=":B3_18" to="B3B2" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="1" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="1" via=":B3_20_0" dir="r" state="m"/>
    <connection from=":B3_20" to="B3B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_10" to="B3A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B2" fromLane="0" toLane="1" via=":B3_21_0" dir="l" state="m"/>
    <connection from=":B3_21" to="B3B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="1" via=":B4_12_0" dir="r" state="m"/>
    <connection from=":B4_12" to="B4C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="1" via=":B4_13_0" dir="L" state="m"/>
    <connection from=":B4_13" to="B4B5" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":B4_2" to="B4A1" fromLane="0" toLane="1" via=":B4_14_0" dir="l" state="m"/>
    <connection from=":B4_14" to="B4A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="1" via=":B4_15_0" dir="r" state="m"/>
    <connection from=":B4_15" to="B4B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_4" to="B4C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_5" to="B4B5" fromLane="0" toLane="1" via=":B4_16_0" dir="l" state="m"/>
    <connection from=":B4_16" to="B4B5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_6" to="B4A1" fromLane="0" toLane="1" via=":B4_17_0" dir="r" state="m"/>
    <connection from=":B4_17" to="B4A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_7" to="B4B3" fromLane="0" toLane="1" via=":B4_18_0" dir="R" state="m"/>
    <connection from=":B4_18" to="B4B3" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="1" via=":B4_19_0" dir="l" state="m"/>
    <connection from=":B4_19" to="B4C4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_9" to="B4B5" fromLane="0" toLane="1" via=":B4_20_0" dir="r" state="m"/>
    <connection from=":B4_20" to="B4B5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_10" to="B4A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_11" to="B4B3" fromLane="0" toLane="1" via=":B4_21_0" dir="l" state="m"/>
    <connection from=":B4_21" to="B4B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B5_0" to="B5B4" fromLane="0" toLane="1" via=":B5_12_0" dir="r" state="m"/>
    <connection from=":B5_12" to="B5B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B5_1" to="B5C5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B5_2" to="B5B6" fromLane="0" toLane="1" via=":B5_13_0" dir="l" state="m"/>
    <connection from=":B5_13" to="B5B6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B5_3" to="B5A1" fromLane="0" toLane="1" via=":B5_14_0" dir="r" state="m"/>
    <connection from=":B5_14" to="B5A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B5_4" to="B5B4" fromLane="0" toLane="1" via=":B5_15_0" dir="R" state="m"/>
    <connection from=":B5_15" to="B5B4" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":B5_5" to="B5C5" fromLane="0" toLane="1" via=":B5_16_0" dir="l" state="m"/>
    <connection from=":B5_16" to="B5C5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B5_6" to="B5B6" fromLane="0" toLane="1" via=":B5_17_0" dir="r" state="m"/>
    <connection from=":B5_17" to="B5B6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B5_7" to="B5A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B5_8" to="B5B4" fromLane="0" toLane="1" via=":B5_18_0" dir="l" state="m"/>
    <connection from=":B5_18" to="B5B4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B5_9" to="B5C5" fromLane="0" toLane="1" via=":B5_19_0" dir="r" state="m"/>
    <connection from=":B5_19" to="B5C5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B5_10" to="B5B6" fromLane="0" toLane="1" via=":B5_20_0" dir="L" state="m"/>
    <connection from=":B5_20" to="B5B6" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":B5_11" to="B5A1" fromLane="0" toLane="1" via=":B5_21_0" dir="l" state="m"/>
    <connection from=":B5_21" to="B5A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B6_0" to="B6A1" fromLane="0" toLane="1" via=":B6_12_0" dir="r" state="m"/>
    <connection from=":B6_12" to="B6A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B6_1" to="B6B5" fromLane="0" toLane="1" via=":B6_13_0" dir="R" state="m"/>
    <connection from=":B6_13" to="B6B5" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":B6_2" to="B6C6" fromLane="0" toLane="1" via=":B6_14_0" dir="l" state="m"/>
    <connection from=":B6_14" to="B6C6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B6_3" to="B6B1" fromLane="0" toLane="1" via=":B6_15_0" dir="r" state="m"/>
    <connection from=":B6_15" to="B6B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B6_4" to="B6A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B6_5" to="B6B5" fromLane="0" toLane="1" via=":B6_16_0" dir="l" state="m"/>
    <connection from=":B6_16" to="B6B5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B6_6" to="B6C6" fromLane="0" toLane="1" via=":B6_17_0" dir="r" state="m"/>
    <connection from=":B6_17" to="B6C6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B6_7" to="B6B1" fromLane="0" toLane="1" via=":B6_18_0" dir="L" state="m"/>
    <connection from=":B6_18" to="B6B1" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":B6_8" to="B6A1" fromLane="0" toLane="1" via=":B6_19_0" dir="l" state="m"/>
    <connection from=":B6_19" to="B6A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B6_9" to="B6B5" fromLane="0" toLane="1" via=":B6_20_0" dir="r" state="m"/>
    <connection from=":B6_20" to="B6B5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B6_10" to="B6C6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B6_11" to="B6B1" fromLane="0" toLane="1" via=":B6_21_0" dir="l" state="m"/>
    <connection from=":B6_21" to="B6B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="1" via=":C1_12_0" dir="r" state="m"/>
    <connection from=":C1_12" to="C1C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_2" to="C1C6" fromLane="0" toLane="1" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1C6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_14_0" dir="r" state="m"/>
    <connection from=":C1_14" to="C1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="1" via=":C1_15_0" dir="L" state="m"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_6" to="C1C6" fromLane="0" toLane="1" via=":C1_17_0" dir="r" state="m"/>
    <connection from=":C1_17" to="C1C6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_7" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_8" to="C1C2" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_9" to="C1B1" fromLane="0" toLane="1" via=":C1_19_0" dir="r" state="m"/>
    <connection from=":C1_19" to="C1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_10" to="C1C6" fromLane="0" toLane="1" via=":C1_20_0" dir="R" state="m"/>
    <connection from=":C1_20" to="C1C6" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C1_11" to="C1D1" fromLane="0" toLane="1" via=":C1_21_0" dir="l" state="m"/>
    <connection from=":C1_21" to="C1D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="1" via=":C2_12_0" dir="r" state="m"/>
    <connection from=":C2_12" to="C2C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="1" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_14_0" dir="r" state="m"/>
    <connection from=":C2_14" to="C2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="1" via=":C2_15_0" dir="L" state="m"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_6" to="C2C1" fromLane="0" toLane="1" via=":C2_17_0" dir="r" state="m"/>
    <connection from=":C2_17" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_7" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_8" to="C2C3" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_9" to="C2B2" fromLane="0" toLane="1" via=":C2_19_0" dir="r" state="m"/>
    <connection from=":C2_19" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_10" to="C2C1" fromLane="0" toLane="1" via=":C2_20_0" dir="R" state="m"/>
    <connection from=":C2_20" to="C2C1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C2_11" to="C2D2" fromLane="0" toLane="1" via=":C2_21_0" dir="l" state="m"/>
    <connection from=":C2_21" to="C2D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_0" to="C3D3" fromLane="0" toLane="1" via=":C3_12_0" dir="r" state="m"/>
    <connection from=":C3_12" to="C3D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_1" to="C3C4" fromLane="0" toLane="1" via=":C3_13_0" dir="L" state="m"/>
    <connection from=":C3_13" to="C3C4" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C3_2" to="C3B3" fromLane="0" toLane="1" via=":C3_14_0" dir="l" state="m"/>
    <connection from=":C3_14" to="C3B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_3" to="C3C2" fromLane="0" toLane="1" via=":C3_15_0" dir="r" state="m"/>
    <connection from=":C3_15" to="C3C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_4" to="C3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_5" to="C3C4" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3C4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_6" to="C3B3" fromLane="0" toLane="1" via=":C3_17_0" dir="r" state="m"/>
    <connection from=":C3_17" to="C3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="1" via=":C3_18_0" dir="R" state="m"/>
    <connection from=":C3_18" to="C3C2" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="1" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3D3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_9" to="C3C4" fromLane="0" toLane="1" via=":C3_20_0" dir="r" state="m"/>
    <connection from=":C3_20" to="C3C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_10" to="C3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3C2" fromLane="0" toLane="1" via=":C3_21_0" dir="l" state="m"/>
    <connection from=":C3_21" to="C3C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="1" via=":C4_12_0" dir="r" state="m"/>
    <connection from=":C4_12" to="C4D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_1" to="C4C5" fromLane="0" toLane="1" via=":C4_13_0" dir="L" state="m"/>
    <connection from=":C4_13" to="C4C5" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="1" via=":C4_14_0" dir="l" state="m"/>
    <connection from=":C4_14" to="C4B4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C4_3" to="C4C3" fromLane="0" toLane="1" via=":C4_15_0" dir="r" state="m"/>
    <connection from=":C4_15" to="C4C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_4" to="C4D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_5" to="C4C5" fromLane="0" toLane="1" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4C5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C4_6" to="C4B4" fromLane="0" toLane="1" via=":C4_17_0" dir="r" state="m"/>
    <connection from=":C4_17" to="C4B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_7" to="C4C3" fromLane="0" toLane="1" via=":C4_18_0" dir="R" state="m"/>
    <connection from=":C4_18" to="C4C3" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C4_8" to="C4D4" fromLane="0" toLane="1" via=":C4_19_0" dir="l" state="m"/>
    <connection from=":C4_19" to="C4D4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C4_9" to="C4C5" fromLane="0" toLane="1" via=":C4_20_0" dir="r" state="m"/>
    <connection from=":C4_20" to="C4C5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_10" to="C4B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_11" to="C4C3" fromLane="0" toLane="1" via=":C4_21_0" dir="l" state="m"/>
    <connection from=":C4_21" to="C4C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C5_0" to="C5C4" fromLane="0" toLane="1" via=":C5_12_0" dir="r" state="m"/>
    <connection from=":C5_12" to="C5C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C5_1" to="C5D5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C5_2" to="C5C6" fromLane="0" toLane="1" via=":C5_13_0" dir="l" state="m"/>
    <connection from=":C5_13" to="C5C6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C5_3" to="C5B5" fromLane="0" toLane="1" via=":C5_14_0" dir="r" state="m"/>
    <connection from=":C5_14" to="C5B5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C5_4" to="C5C4" fromLane="0" toLane="1" via=":C5_15_0" dir="R" state="m"/>
    <connection from=":C5_15" to="C5C4" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C5_5" to="C5D5" fromLane="0" toLane="1" via=":C5_16_0" dir="l" state="m"/>
    <connection from=":C5_16" to="C5D5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C5_6" to="C5C6" fromLane="0" toLane="1" via=":C5_17_0" dir="r" state="m"/>
    <connection from=":C5_17" to="C5C6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C5_7" to="C5B5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C5_8" to="C5C4" fromLane="0" toLane="1" via=":C5_18_0" dir="l" state="m"/>
    <connection from=":C5_18" to="C5C4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C5_9" to="C5D5" fromLane="0" toLane="1" via=":C5_19_0" dir="r" state="m"/>
    <connection from=":C5_19" to="C5D5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C5_10" to="C5C6" fromLane="0" toLane="1" via=":C5_20_0" dir="L" state="m"/>
    <connection from=":C5_20" to="C5C6" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C5_11" to="C5B5" fromLane="0" toLane="1" via=":C5_21_0" dir="l" state="m"/>
    <connection from=":C5_21" to="C5B5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C6_0" to="C6B6" fromLane="0" toLane="1" via=":C6_12_0" dir="r" state="m"/>
    <connection from=":C6_12" to="C6B6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C6_1" to="C6C5" fromLane="0" toLane="1" via=":C6_13_0" dir="R" state="m"/>
    <connection from=":C6_13" to="C6C5" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C6_2" to="C6D6" fromLane="0" toLane="1" via=":C6_14_0" dir="l" state="m"/>
    <connection from=":C6_14" to="C6D6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C6_3" to="C6C1" fromLane="0" toLane="1" via=":C6_15_0" dir="r" state="m"/>
    <connection from=":C6_15" to="C6C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C6_4" to="C6B6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C6_5" to="C6C5" fromLane="0" toLane="1" via=":C6_16_0" dir="l" state="m"/>
    <connection from=":C6_16" to="C6C5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C6_6" to="C6D6" fromLane="0" toLane="1" via=":C6_17_0" dir="r" state="m"/>
    <connection from=":C6_17" to="C6D6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C6_7" to="C6C1" fromLane="0" toLane="1" via=":C6_18_0" dir="L" state="m"/>
    <connection from=":C6_18" to="C6C1" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":C6_8" to="C6B6" fromLane="0" toLane="1" via=":C6_19_0" dir="l" state="m"/>
    <connection from=":C6_19" to="C6B6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C6_9" to="C6C5" fromLane="0" toLane="1" via=":C6_20_0" dir="r" state="m"/>
    <connection from=":C6_20" to="C6C5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C6_10" to="C6D6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C6_11" to="C6C1" fromLane="0" toLane="1" via=":C6_21_0" dir="l" state="m"/>
    <connection from=":C6_21" to="C6C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_0" to="D1D2" fromLane="0" toLane="1" via=":D1_6_0" dir="L" state="m"/>
    <connection from=":D1_6" to="D1D2" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":D1_1" to="D1C1" fromLane="0" toLane="1" via=":D1_7_0" dir="l" state="m"/>
    <connection from=":D1_7" to="D1C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_2" to="D1D6" fromLane="0" toLane="1" via=":D1_8_0" dir="r" state="m"/>
    <connection from=":D1_8" to="D1D6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="1" via=":D1_9_0" dir="l" state="m"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="1" via=":D1_10_0" dir="r" state="m"/>
    <connection from=":D1_10" to="D1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_5" to="D1D6" fromLane="0" toLane="1" via=":D1_11_0" dir="R" state="m"/>
    <connection from=":D1_11" to="D1D6" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":D2_0" to="D2D3" fromLane="0" toLane="1" via=":D2_6_0" dir="L" state="m"/>
    <connection from=":D2_6" to="D2D3" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":D2_1" to="D2C2" fromLane="0" toLane="1" via=":D2_7_0" dir="l" state="m"/>
    <connection from=":D2_7" to="D2C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_2" to="D2D1" fromLane="0" toLane="1" via=":D2_8_0" dir="r" state="m"/>
    <connection from=":D2_8" to="D2D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="1" via=":D2_9_0" dir="l" state="m"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="1" via=":D2_10_0" dir="r" state="m"/>
    <connection from=":D2_10" to="D2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_5" to="D2D1" fromLane="0" toLane="1" via=":D2_11_0" dir="R" state="m"/>
    <connection from=":D2_11" to="D2D1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":D3_0" to="D3D4" fromLane="0" toLane="1" via=":D3_6_0" dir="L" state="m"/>
    <connection from=":D3_6" to="D3D4" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":D3_1" to="D3C3" fromLane="0" toLane="1" via=":D3_7_0" dir="l" state="m"/>
    <connection from=":D3_7" to="D3C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_2" to="D3D2" fromLane="0" toLane="1" via=":D3_8_0" dir="r" state="m"/>
    <connection from=":D3_8" to="D3D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_3" to="D3D4" fromLane="0" toLane="1" via=":D3_9_0" dir="l" state="m"/>
    <connection from=":D3_9" to="D3D4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_4" to="D3C3" fromLane="0" toLane="1" via=":D3_10_0" dir="r" state="m"/>
    <connection from=":D3_10" to="D3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_5" to="D3D2" fromLane="0" toLane="1" via=":D3_11_0" dir="R" state="m"/>
    <connection from=":D3_11" to="D3D2" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":D4_0" to="D4D5" fromLane="0" toLane="1" via=":D4_6_0" dir="L" state="m"/>
    <connection from=":D4_6" to="D4D5" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":D4_1" to="D4C4" fromLane="0" toLane="1" via=":D4_7_0" dir="l" state="m"/>
    <connection from=":D4_7" to="D4C4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D4_2" to="D4D3" fromLane="0" toLane="1" via=":D4_8_0" dir="r" state="m"/>
    <connection from=":D4_8" to="D4D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_3" to="D4D5" fromLane="0" toLane="1" via=":D4_9_0" dir="l" state="m"/>
    <connection from=":D4_9" to="D4D5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D4_4" to="D4C4" fromLane="0" toLane="1" via=":D4_10_0" dir="r" state="m"/>
    <connection from=":D4_10" to="D4C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_5" to="D4D3" fromLane="0" toLane="1" via=":D4_11_0" dir="R" state="m"/>
    <connection from=":D4_11" to="D4D3" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":D5_0" to="D5D4" fromLane="0" toLane="1" via=":D5_6_0" dir="r" state="m"/>
    <connection from=":D5_6" to="D5D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D5_1" to="D5D6" fromLane="0" toLane="1" via=":D5_7_0" dir="l" state="m"/>
    <connection from=":D5_7" to="D5D6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D5_2" to="D5C5" fromLane="0" toLane="1" via=":D5_8_0" dir="r" state="m"/>
    <connection from=":D5_8" to="D5C5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D5_3" to="D5D4" fromLane="0" toLane="1" via=":D5_9_0" dir="R" state="m"/>
    <connection from=":D5_9" to="D5D4" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":D5_4" to="D5D6" fromLane="0" toLane="1" via=":D5_10_0" dir="L" state="m"/>
    <connection from=":D5_10" to="D5D6" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":D5_5" to="D5C5" fromLane="0" toLane="1" via=":D5_11_0" dir="l" state="m"/>
    <connection from=":D5_11" to="D5C5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D6_0" to="D6C6" fromLane="0" toLane="1" via=":D6_6_0" dir="r" state="m"/>
    <connection from=":D6_6" to="D6C6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D6_1" to="D6D5" fromLane="0" toLane="1" via=":D6_7_0" dir="R" state="m"/>
    <connection from=":D6_7" to="D6D5" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":D6_2" to="D6D1" fromLane="0" toLane="1" via=":D6_8_0" dir="L" state="m"/>
    <connection from=":D6_8" to="D6D1" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":D6_3" to="D6C6" fromLane="0" toLane="1" via=":D6_9_0" dir="l" state="m"/>
    <connection from=":D6_9" to="D6C6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D6_4" to="D6D5" fromLane="0" toLane="1" via=":D6_10_0" dir="r" state="m"/>
    <connection from=":D6_10" to="D6D5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D6_5" to="D6D1" fromLane="0" toLane="1" via=":D6_11_0" dir="l" state="m"/>
    <connection from=":D6_11" to="D6D1" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c3" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c4" to=":A1_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c5" to=":A1_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c5" fromLane="0" toLane="0" tl="A1" linkIndex="35" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" tl="A1" linkIndex="30" dir="s" state="M"/>
    <connection from=":A1_w1" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" tl="A1" linkIndex="31" dir="s" state="M"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B6A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w3" to=":A1_c2" fromLane="0" toLane="0" tl="A1" linkIndex="32" dir="s" state="M"/>
    <connection from=":A1_w3" to="A1B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5A1" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w4" to=":A1_c3" fromLane="0" toLane="0" tl="A1" linkIndex="33" dir="s" state="M"/>
    <connection from=":A1_w4" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4A1" to=":A1_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w5" to=":A1_c4" fromLane="0" toLane="0" tl="A1" linkIndex="34" dir="s" state="M"/>
    <connection from=":A1_w5" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3A1" to=":A1_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" tl="B1" linkIndex="15" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" tl="B1" linkIndex="12" dir="s" state="M"/>
    <connection from=":B1_w1" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B6B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" tl="B1" linkIndex="13" dir="s" state="M"/>
    <connection from=":B1_w2" to="B1B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" tl="B1" linkIndex="14" dir="s" state="M"/>
    <connection from=":B1_w3" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c3" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c3" fromLane="0" toLane="0" tl="B2" linkIndex="15" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" tl="B2" linkIndex="12" dir="s" state="M"/>
    <connection from=":B2_w1" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" tl="B2" linkIndex="13" dir="s" state="M"/>
    <connection from=":B2_w2" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w3" to=":B2_c2" fromLane="0" toLane="0" tl="B2" linkIndex="14" dir="s" state="M"/>
    <connection from=":B2_w3" to="B2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c0" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c1" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c2" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w0" to=":B3_c3" fromLane="0" toLane="0" tl="B3" linkIndex="15" dir="s" state="M"/>
    <connection from=":B3_w0" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w1" to=":B3_c0" fromLane="0" toLane="0" tl="B3" linkIndex="12" dir="s" state="M"/>
    <connection from=":B3_w1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B3" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w2" to=":B3_c1" fromLane="0" toLane="0" tl="B3" linkIndex="13" dir="s" state="M"/>
    <connection from=":B3_w2" to="B3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4B3" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w3" to=":B3_c2" fromLane="0" toLane="0" tl="B3" linkIndex="14" dir="s" state="M"/>
    <connection from=":B3_w3" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c0" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c1" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c2" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c3" to=":B4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w0" to=":B4_c3" fromLane="0" toLane="0" tl="B4" linkIndex="15" dir="s" state="M"/>
    <connection from=":B4_w0" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B4" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w1" to=":B4_c0" fromLane="0" toLane="0" tl="B4" linkIndex="12" dir="s" state="M"/>
    <connection from=":B4_w1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B4" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w2" to=":B4_c1" fromLane="0" toLane="0" tl="B4" linkIndex="13" dir="s" state="M"/>
    <connection from=":B4_w2" to="B4A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5B4" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w3" to=":B4_c2" fromLane="0" toLane="0" tl="B4" linkIndex="14" dir="s" state="M"/>
    <connection from=":B4_w3" to="B4B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4B4" to=":B4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c0" to=":B5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c1" to=":B5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c2" to=":B5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_c3" to=":B5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w0" to=":B5_c3" fromLane="0" toLane="0" tl="B5" linkIndex="15" dir="s" state="M"/>
    <connection from=":B5_w0" to="B5B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B5" to=":B5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w1" to=":B5_c0" fromLane="0" toLane="0" tl="B5" linkIndex="12" dir="s" state="M"/>
    <connection from=":B5_w1" to="B5A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B6B5" to=":B5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w2" to=":B5_c1" fromLane="0" toLane="0" tl="B5" linkIndex="13" dir="s" state="M"/>
    <connection from=":B5_w2" to="B5B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5B5" to=":B5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_w3" to=":B5_c2" fromLane="0" toLane="0" tl="B5" linkIndex="14" dir="s" state="M"/>
    <connection from=":B5_w3" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4B5" to=":B5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_c0" to=":B6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_c1" to=":B6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_c2" to=":B6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_c3" to=":B6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_w0" to=":B6_c3" fromLane="0" toLane="0" tl="B6" linkIndex="15" dir="s" state="M"/>
    <connection from=":B6_w0" to="B6A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B6" to=":B6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_w1" to=":B6_c0" fromLane="0" toLane="0" tl="B6" linkIndex="12" dir="s" state="M"/>
    <connection from=":B6_w1" to="B6B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C6B6" to=":B6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_w2" to=":B6_c1" fromLane="0" toLane="0" tl="B6" linkIndex="13" dir="s" state="M"/>
    <connection from=":B6_w2" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5B6" to=":B6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_w3" to=":B6_c2" fromLane="0" toLane="0" tl="B6" linkIndex="14" dir="s" state="M"/>
    <connection from=":B6_w3" to="B6B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B6" to=":B6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c3" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c3" fromLane="0" toLane="0" tl="C1" linkIndex="15" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" tl="C1" linkIndex="12" dir="s" state="M"/>
    <connection from=":C1_w1" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C6C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" tl="C1" linkIndex="13" dir="s" state="M"/>
    <connection from=":C1_w2" to="C1C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w3" to=":C1_c2" fromLane="0" toLane="0" tl="C1" linkIndex="14" dir="s" state="M"/>
    <connection from=":C1_w3" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c1" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c3" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c3" fromLane="0" toLane="0" tl="C2" linkIndex="15" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" tl="C2" linkIndex="12" dir="s" state="M"/>
    <connection from=":C2_w1" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" tl="C2" linkIndex="13" dir="s" state="M"/>
    <connection from=":C2_w2" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w3" to=":C2_c2" fromLane="0" toLane="0" tl="C2" linkIndex="14" dir="s" state="M"/>
    <connection from=":C2_w3" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c0" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c1" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c2" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w0" to=":C3_c3" fromLane="0" toLane="0" tl="C3" linkIndex="15" dir="s" state="M"/>
    <connection from=":C3_w0" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C3" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w1" to=":C3_c0" fromLane="0" toLane="0" tl="C3" linkIndex="12" dir="s" state="M"/>
    <connection from=":C3_w1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3C3" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w2" to=":C3_c1" fromLane="0" toLane="0" tl="C3" linkIndex="13" dir="s" state="M"/>
    <connection from=":C3_w2" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4C3" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w3" to=":C3_c2" fromLane="0" toLane="0" tl="C3" linkIndex="14" dir="s" state="M"/>
    <connection from=":C3_w3" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3C3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c0" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c1" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c2" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c3" to=":C4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w0" to=":C4_c3" fromLane="0" toLane="0" tl="C4" linkIndex="15" dir="s" state="M"/>
    <connection from=":C4_w0" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C4" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w1" to=":C4_c0" fromLane="0" toLane="0" tl="C4" linkIndex="12" dir="s" state="M"/>
    <connection from=":C4_w1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4C4" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w2" to=":C4_c1" fromLane="0" toLane="0" tl="C4" linkIndex="13" dir="s" state="M"/>
    <connection from=":C4_w2" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5C4" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w3" to=":C4_c2" fromLane="0" toLane="0" tl="C4" linkIndex="14" dir="s" state="M"/>
    <connection from=":C4_w3" to="C4C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4C4" to=":C4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c0" to=":C5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c1" to=":C5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c2" to=":C5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_c3" to=":C5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w0" to=":C5_c3" fromLane="0" toLane="0" tl="C5" linkIndex="15" dir="s" state="M"/>
    <connection from=":C5_w0" to="C5C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B5C5" to=":C5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w1" to=":C5_c0" fromLane="0" toLane="0" tl="C5" linkIndex="12" dir="s" state="M"/>
    <connection from=":C5_w1" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C6C5" to=":C5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w2" to=":C5_c1" fromLane="0" toLane="0" tl="C5" linkIndex="13" dir="s" state="M"/>
    <connection from=":C5_w2" to="C5C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D5C5" to=":C5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_w3" to=":C5_c2" fromLane="0" toLane="0" tl="C5" linkIndex="14" dir="s" state="M"/>
    <connection from=":C5_w3" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4C5" to=":C5_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_c0" to=":C6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_c1" to=":C6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_c2" to=":C6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_c3" to=":C6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_w0" to=":C6_c3" fromLane="0" toLane="0" tl="C6" linkIndex="15" dir="s" state="M"/>
    <connection from=":C6_w0" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C6" to=":C6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_w1" to=":C6_c0" fromLane="0" toLane="0" tl="C6" linkIndex="12" dir="s" state="M"/>
    <connection from=":C6_w1" to="C6C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D6C6" to=":C6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_w2" to=":C6_c1" fromLane="0" toLane="0" tl="C6" linkIndex="13" dir="s" state="M"/>
    <connection from=":C6_w2" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5C6" to=":C6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_w3" to=":C6_c2" fromLane="0" toLane="0" tl="C6" linkIndex="14" dir="s" state="M"/>
    <connection from=":C6_w3" to="C6C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B6C6" to=":C6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c0" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c2" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to=":D1_c2" fromLane="0" toLane="0" tl="D1" linkIndex="8" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D6D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w1" to=":D1_c0" fromLane="0" toLane="0" tl="D1" linkIndex="6" dir="s" state="M"/>
    <connection from=":D1_w1" to="D1D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w2" to=":D1_c1" fromLane="0" toLane="0" tl="D1" linkIndex="7" dir="s" state="M"/>
    <connection from=":D1_w2" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D1" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c0" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c1" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to=":D2_c2" fromLane="0" toLane="0" tl="D2" linkIndex="8" dir="s" state="M"/>
    <connection from=":D2_w0" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w1" to=":D2_c0" fromLane="0" toLane="0" tl="D2" linkIndex="6" dir="s" state="M"/>
    <connection from=":D2_w1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2D2" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w2" to=":D2_c1" fromLane="0" toLane="0" tl="D2" linkIndex="7" dir="s" state="M"/>
    <connection from=":D2_w2" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c0" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c1" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c2" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w0" to=":D3_c2" fromLane="0" toLane="0" tl="D3" linkIndex="8" dir="s" state="M"/>
    <connection from=":D3_w0" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D3" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w1" to=":D3_c0" fromLane="0" toLane="0" tl="D3" linkIndex="6" dir="s" state="M"/>
    <connection from=":D3_w1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3D3" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w2" to=":D3_c1" fromLane="0" toLane="0" tl="D3" linkIndex="7" dir="s" state="M"/>
    <connection from=":D3_w2" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4D3" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c0" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c1" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c2" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w0" to=":D4_c2" fromLane="0" toLane="0" tl="D4" linkIndex="8" dir="s" state="M"/>
    <connection from=":D4_w0" to="D4D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D4" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w1" to=":D4_c0" fromLane="0" toLane="0" tl="D4" linkIndex="6" dir="s" state="M"/>
    <connection from=":D4_w1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4D4" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w2" to=":D4_c1" fromLane="0" toLane="0" tl="D4" linkIndex="7" dir="s" state="M"/>
    <connection from=":D4_w2" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D5D4" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_c0" to=":D5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_c1" to=":D5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_c2" to=":D5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_w0" to=":D5_c2" fromLane="0" toLane="0" tl="D5" linkIndex="8" dir="s" state="M"/>
    <connection from=":D5_w0" to="D5D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C5D5" to=":D5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_w1" to=":D5_c0" fromLane="0" toLane="0" tl="D5" linkIndex="6" dir="s" state="M"/>
    <connection from=":D5_w1" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D6D5" to=":D5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_w2" to=":D5_c1" fromLane="0" toLane="0" tl="D5" linkIndex="7" dir="s" state="M"/>
    <connection from=":D5_w2" to="D5D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4D5" to=":D5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_c0" to=":D6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_c1" to=":D6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_c2" to=":D6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_w0" to=":D6_c2" fromLane="0" toLane="0" tl="D6" linkIndex="8" dir="s" state="M"/>
    <connection from=":D6_w0" to="D6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D6" to=":D6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_w1" to=":D6_c0" fromLane="0" toLane="0" tl="D6" linkIndex="6" dir="s" state="M"/>
    <connection from=":D6_w1" to="D6D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D5D6" to=":D6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_w2" to=":D6_c1" fromLane="0" toLane="0" tl="D6" linkIndex="7" dir="s" state="M"/>
    <connection from=":D6_w2" to="D6D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C6D6" to=":D6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
