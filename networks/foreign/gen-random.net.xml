<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-20T19:19:35.725554+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <random_network>
        <rand value="true"/>
        <rand.iterations value="60"/>
        <rand.max-distance value="220"/>
        <rand.min-distance value="90"/>
        <rand.min-angle value="45"/>
    </random_network>

    <output>
        <output-file value="gen-random.net.xml"/>
    </output>

    <processing>
        <random-lanenumber value="true"/>
    </processing>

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

    <location netOffset="734.87,671.79" convBoundary="0.00,0.00,1339.05,1474.21" origBoundary="-734.87,-671.79,604.18,802.42" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="7.13" length="7.61" shape="743.54,681.26 739.65,679.82 736.61,679.64 736.24,679.81"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.59" shape="743.54,681.26 737.44,678.33 733.32,676.21 729.33,673.84 723.66,670.14"/>
        <lane id=":1_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.59" shape="744.92,678.38 738.94,675.50 734.89,673.42 730.99,671.09 725.43,667.47"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="9.14" length="5.09" shape="744.92,678.38 740.69,675.54"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" disallow="pedestrian" speed="7.13" length="4.71" shape="736.24,679.81 734.42,680.70 733.08,683.03"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian" speed="9.14" length="16.12" shape="740.69,675.54 739.97,675.06 737.57,671.08 737.71,666.43 740.39,661.12"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="6.34" length="5.32" shape="745.64,664.79 744.42,667.20 744.36,669.30 744.62,669.74"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.34" shape="745.64,664.79 741.41,670.12 738.08,673.72 735.39,677.42 733.08,683.03"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" disallow="pedestrian" speed="9.63" length="5.42" shape="743.01,662.95 739.38,666.97"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian" speed="6.34" length="4.29" shape="744.62,669.74 745.45,671.10 747.69,672.60"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian" speed="9.63" length="15.14" shape="739.38,666.97 739.02,667.37 734.75,669.60 730.22,669.63 725.43,667.47"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="7.81" length="9.18" shape="727.19,664.80 729.57,665.59 732.13,664.94 734.86,662.83 735.23,662.38"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.98" shape="727.19,664.80 732.52,667.68 736.86,668.99 741.48,670.16 747.69,672.60"/>
        <lane id=":1_8_1" index="1" disallow="pedestrian" speed="13.89" length="21.98" shape="727.19,664.80 732.31,668.13 736.17,670.44 740.33,672.60 746.31,675.49"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" disallow="pedestrian" speed="10.76" length="4.80" shape="727.19,664.80 730.78,667.99"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" disallow="pedestrian" speed="7.81" length="4.01" shape="735.23,662.38 737.77,659.28"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" disallow="pedestrian" speed="10.76" length="15.92" shape="730.78,667.99 731.14,668.31 733.44,672.52 734.09,677.42 733.08,683.03"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" disallow="pedestrian" speed="8.43" length="8.25" shape="726.97,681.14 727.61,677.71 727.27,674.73 726.46,673.17"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" disallow="pedestrian" speed="13.89" length="24.07" shape="726.97,681.14 729.19,674.22 731.09,669.59 733.64,665.27 737.77,659.28"/>
        <lane id=":1_12_1" index="1" disallow="pedestrian" speed="13.89" length="24.07" shape="730.03,682.09 732.15,675.44 733.98,671.00 736.43,666.86 740.39,661.12"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" disallow="pedestrian" speed="9.10" length="6.23" shape="730.03,682.09 732.49,676.97 732.92,676.63"/>
    </edge>
    <edge id=":1_21" function="internal">
        <lane id=":1_21_0" index="0" disallow="pedestrian" speed="8.43" length="4.17" shape="726.46,673.17 725.96,672.21 723.66,670.14"/>
    </edge>
    <edge id=":1_22" function="internal">
        <lane id=":1_22_0" index="0" disallow="pedestrian" speed="9.10" length="14.55" shape="732.92,676.63 736.03,674.17 740.63,673.67 746.31,675.49"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="21 -21">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="746.57,670.30 741.05,681.84" outlineShape="748.42,671.07 742.81,682.80 740.69,681.80 739.06,681.37 739.24,680.98 744.77,669.43 746.04,667.74 745.99,667.90 746.05,668.85 746.47,669.72 747.25,670.48"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="7 -7">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="735.32,660.00 745.80,667.34" outlineShape="736.46,658.36 746.95,665.71 747.03,665.76 746.29,666.85 745.99,667.90 746.05,668.85 746.47,669.72 746.59,669.83 744.65,668.98 734.17,661.64 733.92,661.47 734.81,660.53"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="3 -3">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="724.45,672.58 729.74,664.57" outlineShape="722.78,671.48 728.07,663.47 728.13,663.38 729.22,663.93 730.47,663.87 731.81,663.28 731.90,663.21 731.41,665.67 726.12,673.68 725.46,674.68 725.10,673.84 724.12,672.57"/>
    </edge>
    <edge id=":1_c3" function="crossing" crossingEdges="11 -11">
        <lane id=":1_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="735.20,681.59 726.03,678.76" outlineShape="734.61,683.50 725.44,680.67 725.89,678.70 725.99,676.90 725.95,676.65 726.62,676.85 735.79,679.68 737.65,681.25 737.31,681.24 736.09,681.58 735.20,682.33"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.08" width="4.00" shape="734.61,683.50 736.52,684.09 741.99,684.51 742.85,682.70 740.69,681.80 738.84,681.31 737.31,681.24 736.09,681.58 735.20,682.33"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="748.38,671.16 749.24,669.35 748.58,666.85 746.95,665.71 746.29,666.85 745.99,667.90 746.05,668.85 746.47,669.72 747.25,670.48"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.07" width="4.00" shape="736.46,658.36 734.82,657.21 729.17,661.80 728.07,663.47 729.22,663.93 730.47,663.87 731.81,663.28 733.26,662.16 734.81,660.53"/>
    </edge>
    <edge id=":1_w3" function="walkingarea">
        <lane id=":1_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.75" width="4.00" shape="722.78,671.48 721.68,673.15 723.53,680.09 725.44,680.67 725.89,678.70 725.99,676.90 725.73,675.28 725.10,673.84 724.12,672.57"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" disallow="pedestrian" speed="6.19" length="8.15" shape="690.16,828.17 688.92,824.58 687.17,823.05 685.20,823.54"/>
    </edge>
    <edge id=":10_1" function="internal">
        <lane id=":10_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.82" shape="690.16,828.17 688.31,819.59 686.45,813.19 683.74,808.04 682.02,806.15"/>
    </edge>
    <edge id=":10_2" function="internal">
        <lane id=":10_2_0" index="0" disallow="pedestrian" speed="13.89" length="31.72" shape="690.16,828.17 688.43,819.01 688.01,812.08 689.01,805.22 691.53,796.25"/>
        <lane id=":10_2_1" index="1" disallow="pedestrian" speed="13.89" length="31.72" shape="693.29,827.50 691.55,818.59 691.11,812.22 692.08,805.91 694.59,797.19"/>
    </edge>
    <edge id=":10_4" function="internal">
        <lane id=":10_4_0" index="0" disallow="pedestrian" speed="8.76" length="17.41" shape="693.29,827.50 692.39,820.07 693.39,814.95 696.27,812.15 696.96,812.08"/>
    </edge>
    <edge id=":10_21" function="internal">
        <lane id=":10_21_0" index="0" disallow="pedestrian" speed="6.19" length="4.08" shape="685.20,823.54 684.92,823.60 682.17,826.23"/>
    </edge>
    <edge id=":10_22" function="internal">
        <lane id=":10_22_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="682.02,806.15 679.31,803.18"/>
    </edge>
    <edge id=":10_23" function="internal">
        <lane id=":10_23_0" index="0" disallow="pedestrian" speed="8.76" length="4.10" shape="696.96,812.08 701.04,811.67"/>
    </edge>
    <edge id=":10_5" function="internal">
        <lane id=":10_5_0" index="0" disallow="pedestrian" speed="7.43" length="11.10" shape="700.66,814.85 697.78,815.29 696.11,817.43 695.66,821.28 695.87,822.86"/>
    </edge>
    <edge id=":10_6" function="internal">
        <lane id=":10_6_0" index="0" disallow="pedestrian" speed="13.12" length="18.52" shape="700.66,814.85 696.38,815.19 691.87,817.20 687.13,820.88 684.89,823.29"/>
    </edge>
    <edge id=":10_7" function="internal">
        <lane id=":10_7_0" index="0" disallow="pedestrian" speed="13.89" length="24.84" shape="700.66,814.85 694.18,813.47 689.05,811.09 684.38,807.67 679.31,803.18"/>
    </edge>
    <edge id=":10_8" function="internal">
        <lane id=":10_8_0" index="0" disallow="pedestrian" speed="9.23" length="17.86" shape="700.66,814.85 696.12,813.25 693.59,809.78 693.08,804.42 693.77,801.12"/>
    </edge>
    <edge id=":10_24" function="internal">
        <lane id=":10_24_0" index="0" disallow="pedestrian" speed="7.43" length="4.01" shape="695.87,822.86 696.41,826.84"/>
    </edge>
    <edge id=":10_25" function="internal">
        <lane id=":10_25_0" index="0" disallow="pedestrian" speed="13.12" length="4.01" shape="684.89,823.29 682.17,826.23"/>
    </edge>
    <edge id=":10_26" function="internal">
        <lane id=":10_26_0" index="0" disallow="pedestrian" speed="9.23" length="4.02" shape="693.77,801.12 694.59,797.19"/>
    </edge>
    <edge id=":10_9" function="internal">
        <lane id=":10_9_0" index="0" disallow="pedestrian" speed="7.99" length="11.38" shape="697.65,798.13 696.39,803.73 696.54,807.85 697.31,809.16"/>
    </edge>
    <edge id=":10_10" function="internal">
        <lane id=":10_10_0" index="0" disallow="pedestrian" speed="13.89" length="25.03" shape="697.65,798.13 695.92,805.27 695.14,812.40 695.31,819.57 695.81,822.87"/>
    </edge>
    <edge id=":10_11" function="internal">
        <lane id=":10_11_0" index="0" disallow="pedestrian" speed="13.89" length="32.24" shape="697.65,798.13 694.88,805.47 691.18,812.87 686.85,819.92 682.17,826.23"/>
    </edge>
    <edge id=":10_12" function="internal">
        <lane id=":10_12_0" index="0" disallow="pedestrian" speed="9.10" length="11.89" shape="697.65,798.13 694.55,804.79 690.91,807.51"/>
    </edge>
    <edge id=":10_27" function="internal">
        <lane id=":10_27_0" index="0" disallow="pedestrian" speed="7.99" length="4.72" shape="697.31,809.16 698.09,810.50 701.04,811.67"/>
    </edge>
    <edge id=":10_28" function="internal">
        <lane id=":10_28_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="695.81,822.87 696.41,826.84"/>
    </edge>
    <edge id=":10_29" function="internal">
        <lane id=":10_29_0" index="0" disallow="pedestrian" speed="9.10" length="13.01" shape="690.91,807.51 690.46,807.85 685.38,807.31 679.31,803.18"/>
    </edge>
    <edge id=":10_13" function="internal">
        <lane id=":10_13_0" index="0" disallow="pedestrian" speed="6.19" length="6.53" shape="683.60,798.43 686.23,800.22 688.42,800.45 689.34,799.76"/>
    </edge>
    <edge id=":10_14" function="internal">
        <lane id=":10_14_0" index="0" disallow="pedestrian" speed="13.89" length="18.52" shape="683.60,798.43 688.36,803.43 691.64,807.36 695.27,810.14 697.13,810.63"/>
    </edge>
    <edge id=":10_15" function="internal">
        <lane id=":10_15_0" index="0" disallow="pedestrian" speed="13.89" length="30.68" shape="681.46,800.81 688.20,807.74 692.33,813.92 694.76,820.06 696.41,826.84"/>
    </edge>
    <edge id=":10_16" function="internal">
        <lane id=":10_16_0" index="0" disallow="pedestrian" speed="11.38" length="24.66" shape="681.46,800.81 686.15,806.59 687.83,812.76 686.51,819.30 684.31,822.81"/>
    </edge>
    <edge id=":10_30" function="internal">
        <lane id=":10_30_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="689.34,799.76 690.19,799.13 691.53,796.25"/>
    </edge>
    <edge id=":10_31" function="internal">
        <lane id=":10_31_0" index="0" disallow="pedestrian" speed="13.89" length="4.04" shape="697.13,810.63 701.04,811.67"/>
    </edge>
    <edge id=":10_32" function="internal">
        <lane id=":10_32_0" index="0" disallow="pedestrian" speed="11.38" length="4.03" shape="684.31,822.81 682.17,826.23"/>
    </edge>
    <edge id=":10_17" function="internal">
        <lane id=":10_17_0" index="0" disallow="pedestrian" speed="10.38" length="19.65" shape="679.69,824.19 683.33,818.43 684.47,813.01 683.14,807.93 681.85,806.33"/>
    </edge>
    <edge id=":10_18" function="internal">
        <lane id=":10_18_0" index="0" disallow="pedestrian" speed="13.89" length="30.58" shape="679.69,824.19 683.60,818.58 686.34,812.70 688.71,805.58 691.53,796.25"/>
    </edge>
    <edge id=":10_19" function="internal">
        <lane id=":10_19_0" index="0" disallow="pedestrian" speed="13.89" length="6.13" shape="679.69,824.19 683.89,819.72"/>
    </edge>
    <edge id=":10_20" function="internal">
        <lane id=":10_20_0" index="0" disallow="pedestrian" speed="8.10" length="2.93" shape="679.69,824.19 681.97,822.34"/>
    </edge>
    <edge id=":10_33" function="internal">
        <lane id=":10_33_0" index="0" disallow="pedestrian" speed="10.38" length="4.05" shape="681.85,806.33 679.31,803.18"/>
    </edge>
    <edge id=":10_34" function="internal">
        <lane id=":10_34_0" index="0" disallow="pedestrian" speed="13.89" length="19.59" shape="683.89,819.72 685.26,818.27 690.67,814.21 695.93,812.01 701.04,811.67"/>
    </edge>
    <edge id=":10_35" function="internal">
        <lane id=":10_35_0" index="0" disallow="pedestrian" speed="8.10" length="19.11" shape="681.97,822.34 684.55,820.25 689.56,819.34 693.81,821.52 696.41,826.84"/>
    </edge>
    <edge id=":10_c0" function="crossing" crossingEdges="46 -46">
        <lane id=":10_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="697.56,824.55 688.17,826.55" outlineShape="697.98,826.50 688.59,828.51 688.09,826.80 687.44,825.69 686.65,825.18 685.82,825.26 687.76,824.59 697.15,822.59 697.37,822.54 697.42,823.27"/>
    </edge>
    <edge id=":10_c1" function="crossing" crossingEdges="48 -48">
        <lane id=":10_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="699.24,809.85 698.49,816.20" outlineShape="701.23,810.08 700.47,816.44 699.08,816.56 698.08,817.31 697.54,818.52 696.50,815.97 697.25,809.61 698.19,807.37 698.60,808.52 699.67,809.59"/>
    </edge>
    <edge id=":10_c2" function="crossing" crossingEdges="-11 11">
        <lane id=":10_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="689.41,797.69 698.59,800.51" outlineShape="690.00,795.78 699.18,798.60 699.27,798.63 699.18,798.60 698.31,801.93 698.23,802.50 698.00,802.43 688.82,799.60 686.96,798.61 687.91,798.60 688.74,798.12 689.43,797.18"/>
    </edge>
    <edge id=":10_c3" function="crossing" crossingEdges="52 -52">
        <lane id=":10_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="679.72,805.71 686.16,798.58" outlineShape="678.17,804.44 684.68,797.24 685.88,798.16 686.96,798.61 687.91,798.60 688.74,798.12 687.64,799.93 681.21,807.05 680.88,807.41 680.75,807.15"/>
    </edge>
    <edge id=":10_c4" function="crossing" crossingEdges="56 -56">
        <lane id=":10_c4_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="684.67,825.70 679.73,821.63" outlineShape="683.40,827.24 678.46,823.18 680.75,819.89 681.00,820.09 685.94,824.15 687.35,825.63 686.65,825.18 685.71,825.27 684.63,825.96"/>
    </edge>
    <edge id=":10_w0" function="walkingarea">
        <lane id=":10_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="683.40,827.24 684.95,828.51 686.63,828.92 688.59,828.51 688.09,826.80 687.44,825.69 686.65,825.18 685.71,825.27 684.63,825.96"/>
    </edge>
    <edge id=":10_w1" function="walkingarea">
        <lane id=":10_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.60" width="4.00" shape="697.98,826.50 699.94,826.09 700.24,818.42 700.47,816.44 699.08,816.56 698.08,817.31 697.47,818.67 697.25,820.66 697.42,823.27"/>
    </edge>
    <edge id=":10_w2" function="walkingarea">
        <lane id=":10_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.35" width="4.00" shape="701.23,810.08 701.46,808.10 701.09,799.19 699.18,798.60 698.31,801.93 697.92,804.70 698.02,806.89 698.60,808.52 699.67,809.59"/>
    </edge>
    <edge id=":10_w3" function="walkingarea">
        <lane id=":10_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="690.00,795.78 688.09,795.19 686.02,795.76 684.68,797.24 685.88,798.16 686.96,798.61 687.91,798.60 688.74,798.12 689.43,797.18"/>
    </edge>
    <edge id=":10_w4" function="walkingarea">
        <lane id=":10_w4_0" index="0" allow="pedestrian" speed="2.78" length="11.91" width="4.00" shape="678.24,804.37 676.90,805.85 676.91,821.91 678.46,823.18 680.89,819.69 682.34,816.34 682.79,813.13 682.26,810.07 680.75,807.15"/>
    </edge>
    <edge id=":101_0" function="internal">
        <lane id=":101_0_0" index="0" disallow="pedestrian" speed="13.89" length="17.13" shape="255.86,1006.95 253.67,1002.69 251.70,1000.01 249.15,997.83 245.20,995.06"/>
        <lane id=":101_0_1" index="1" disallow="pedestrian" speed="13.89" length="17.13" shape="258.75,1005.58 256.34,1000.87 254.18,997.91 251.37,995.49 247.02,992.44"/>
    </edge>
    <edge id=":101_2" function="internal">
        <lane id=":101_2_0" index="0" disallow="pedestrian" speed="13.89" length="5.91" shape="258.75,1005.58 256.68,1000.04"/>
    </edge>
    <edge id=":101_3" function="internal">
        <lane id=":101_3_0" index="0" disallow="pedestrian" speed="8.41" length="3.32" shape="258.75,1005.58 257.92,1002.36"/>
    </edge>
    <edge id=":101_13" function="internal">
        <lane id=":101_13_0" index="0" disallow="pedestrian" speed="13.89" length="17.41" shape="256.68,1000.04 256.33,999.13 255.93,994.12 256.93,989.22 258.76,983.07"/>
    </edge>
    <edge id=":101_14" function="internal">
        <lane id=":101_14_0" index="0" disallow="pedestrian" speed="8.41" length="15.44" shape="257.92,1002.36 257.61,1001.17 258.78,997.62 262.26,994.94 268.05,993.12"/>
    </edge>
    <edge id=":101_4" function="internal">
        <lane id=":101_4_0" index="0" disallow="pedestrian" speed="7.01" length="7.94" shape="268.68,996.26 264.54,997.49 261.98,999.23 261.77,999.71"/>
    </edge>
    <edge id=":101_5" function="internal">
        <lane id=":101_5_0" index="0" disallow="pedestrian" speed="13.89" length="18.57" shape="268.68,996.26 262.62,996.96 256.99,996.55 251.79,995.05 250.55,994.37"/>
    </edge>
    <edge id=":101_6" function="internal">
        <lane id=":101_6_0" index="0" disallow="pedestrian" speed="8.48" length="17.84" shape="268.68,996.26 262.64,996.51 258.97,994.40 257.68,989.92 258.13,987.05"/>
    </edge>
    <edge id=":101_15" function="internal">
        <lane id=":101_15_0" index="0" disallow="pedestrian" speed="7.01" length="4.72" shape="261.77,999.71 261.02,1001.47 261.64,1004.20"/>
    </edge>
    <edge id=":101_16" function="internal">
        <lane id=":101_16_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="250.55,994.37 247.02,992.44"/>
    </edge>
    <edge id=":101_17" function="internal">
        <lane id=":101_17_0" index="0" disallow="pedestrian" speed="8.48" length="4.03" shape="258.13,987.05 258.76,983.07"/>
    </edge>
    <edge id=":101_7" function="internal">
        <lane id=":101_7_0" index="0" disallow="pedestrian" speed="6.18" length="6.73" shape="261.84,983.94 261.39,987.16 262.17,989.24 263.31,989.77"/>
    </edge>
    <edge id=":101_8" function="internal">
        <lane id=":101_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.04" shape="261.84,983.94 260.06,989.90 259.11,994.29 259.48,998.58 261.64,1004.20"/>
    </edge>
    <edge id=":101_9" function="internal">
        <lane id=":101_9_0" index="0" disallow="pedestrian" speed="8.69" length="17.15" shape="261.84,983.94 259.25,990.37 255.92,993.92 251.84,994.61 250.73,994.11"/>
    </edge>
    <edge id=":101_18" function="internal">
        <lane id=":101_18_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="263.31,989.77 264.18,990.18 267.43,989.98"/>
    </edge>
    <edge id=":101_19" function="internal">
        <lane id=":101_19_0" index="0" disallow="pedestrian" speed="8.69" length="4.07" shape="250.73,994.11 247.02,992.44"/>
    </edge>
    <edge id=":101_10" function="internal">
        <lane id=":101_10_0" index="0" disallow="pedestrian" speed="6.51" length="7.23" shape="250.67,987.18 253.35,988.43 255.59,988.17 257.03,986.74"/>
    </edge>
    <edge id=":101_11" function="internal">
        <lane id=":101_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.72" shape="250.67,987.18 255.70,990.29 260.28,992.32 263.98,993.17"/>
    </edge>
    <edge id=":101_12" function="internal">
        <lane id=":101_12_0" index="0" disallow="pedestrian" speed="13.89" length="19.65" shape="248.85,989.81 253.60,993.15 256.66,995.80 259.01,999.06 261.64,1004.20"/>
    </edge>
    <edge id=":101_20" function="internal">
        <lane id=":101_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.09" shape="257.03,986.74 257.39,986.38 258.76,983.07"/>
    </edge>
    <edge id=":101_21" function="internal">
        <lane id=":101_21_0" index="0" disallow="pedestrian" speed="13.89" length="4.08" shape="263.98,993.17 264.39,993.26 268.05,993.12"/>
    </edge>
    <edge id=":101_c0" function="crossing" crossingEdges="238 -238">
        <lane id=":101_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="262.23,1001.71 253.56,1005.83" outlineShape="263.09,1003.52 254.41,1007.63 252.97,1004.73 252.58,1004.08 252.70,1004.02 261.37,999.91 263.77,999.90 263.58,1000.03 262.87,1001.05 262.71,1002.22"/>
    </edge>
    <edge id=":101_c1" function="crossing" crossingEdges="-102 102">
        <lane id=":101_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="265.15,988.80 267.03,998.22" outlineShape="267.11,988.41 268.99,997.83 269.01,997.92 268.99,997.83 266.64,998.42 265.15,999.03 265.07,998.61 263.19,989.19 263.16,987.08 263.60,987.92 264.40,988.42 265.57,988.59"/>
    </edge>
    <edge id=":101_c2" function="crossing" crossingEdges="240 -240">
        <lane id=":101_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="256.67,984.57 262.83,986.30" outlineShape="257.22,982.64 263.38,984.38 263.08,985.89 263.16,987.08 263.60,987.92 264.40,988.42 262.29,988.23 256.13,986.49 255.20,986.23 255.84,985.65 256.59,984.39"/>
    </edge>
    <edge id=":101_c3" function="crossing" crossingEdges="246 -246">
        <lane id=":101_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="245.93,997.52 253.23,987.01" outlineShape="244.28,996.38 251.59,985.87 251.64,985.78 251.59,985.87 252.84,986.54 253.97,986.73 254.97,986.43 255.51,985.95 254.87,988.15 247.57,998.66 246.97,998.24"/>
    </edge>
    <edge id=":101_w0" function="walkingarea">
        <lane id=":101_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.41" width="4.00" shape="244.28,996.38 243.14,998.02 252.61,1008.49 254.41,1007.63 252.97,1004.73 251.73,1002.64 250.46,1001.06 248.95,999.70 246.97,998.24"/>
    </edge>
    <edge id=":101_w1" function="walkingarea">
        <lane id=":101_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.07" width="4.00" shape="263.09,1003.52 264.89,1002.66 269.38,999.79 268.99,997.83 266.64,998.42 264.84,999.16 263.58,1000.03 262.87,1001.05 262.71,1002.22"/>
    </edge>
    <edge id=":101_w2" function="walkingarea">
        <lane id=":101_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="267.11,988.41 266.72,986.45 265.30,984.92 263.38,984.38 263.08,985.89 263.16,987.08 263.60,987.92 264.40,988.42 265.57,988.59"/>
    </edge>
    <edge id=":101_w3" function="walkingarea">
        <lane id=":101_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.94" width="4.00" shape="257.22,982.64 255.29,982.10 252.73,984.22 251.59,985.87 252.84,986.54 253.97,986.73 254.97,986.43 255.84,985.65 256.59,984.39"/>
    </edge>
    <edge id=":109_0" function="internal">
        <lane id=":109_0_0" index="0" disallow="pedestrian" speed="13.89" length="18.92" shape="613.60,1113.21 610.94,1108.24 609.27,1104.71 607.22,1101.48 603.42,1097.43"/>
    </edge>
    <edge id=":109_1" function="internal">
        <lane id=":109_1_0" index="0" disallow="pedestrian" speed="10.31" length="2.83" shape="616.35,1111.58 615.46,1108.88"/>
    </edge>
    <edge id=":109_6" function="internal">
        <lane id=":109_6_0" index="0" disallow="pedestrian" speed="10.31" length="13.91" shape="615.46,1108.88 615.35,1108.52 615.66,1104.93 617.28,1100.81 620.21,1096.16"/>
    </edge>
    <edge id=":109_2" function="internal">
        <lane id=":109_2_0" index="0" disallow="pedestrian" speed="9.15" length="8.42" shape="622.79,1098.05 620.34,1101.84 618.91,1105.09 618.85,1105.43"/>
    </edge>
    <edge id=":109_3" function="internal">
        <lane id=":109_3_0" index="0" disallow="pedestrian" speed="9.56" length="18.66" shape="622.79,1098.05 618.73,1101.93 614.14,1103.12 609.04,1101.62 606.65,1099.84"/>
    </edge>
    <edge id=":109_7" function="internal">
        <lane id=":109_7_0" index="0" disallow="pedestrian" speed="9.15" length="4.62" shape="618.85,1105.43 618.49,1107.79 619.10,1109.94"/>
    </edge>
    <edge id=":109_8" function="internal">
        <lane id=":109_8_0" index="0" disallow="pedestrian" speed="9.56" length="4.03" shape="606.65,1099.84 603.42,1097.43"/>
    </edge>
    <edge id=":109_4" function="internal">
        <lane id=":109_4_0" index="0" disallow="pedestrian" speed="7.75" length="9.39" shape="607.81,1092.77 611.89,1096.10 615.32,1097.77 615.63,1097.77"/>
    </edge>
    <edge id=":109_5" function="internal">
        <lane id=":109_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.18" shape="605.61,1095.10 610.08,1099.11 613.18,1101.88 615.86,1104.96 619.10,1109.94"/>
    </edge>
    <edge id=":109_9" function="internal">
        <lane id=":109_9_0" index="0" disallow="pedestrian" speed="7.75" length="5.13" shape="615.63,1097.77 618.09,1097.79 620.21,1096.16"/>
    </edge>
    <edge id=":109_c0" function="crossing" crossingEdges="248 -248">
        <lane id=":109_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="619.45,1107.40 611.20,1112.31" outlineShape="620.47,1109.12 612.22,1114.03 610.33,1110.58 620.96,1104.18 620.53,1105.16 620.12,1106.73 620.10,1108.05"/>
    </edge>
    <edge id=":109_c1" function="crossing" crossingEdges="-234 234">
        <lane id=":109_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="617.74,1096.84 622.91,1100.61" outlineShape="618.92,1095.22 624.09,1098.99 622.51,1101.29 621.90,1102.35 621.73,1102.22 616.56,1098.45 615.19,1096.05 616.69,1096.35 617.94,1096.08"/>
    </edge>
    <edge id=":109_c2" function="crossing" crossingEdges="-110 110">
        <lane id=":109_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="603.78,1099.97 610.36,1092.98" outlineShape="602.32,1098.60 608.90,1091.61 611.27,1093.67 611.98,1094.18 605.12,1101.47 605.05,1101.38"/>
    </edge>
    <edge id=":109_w0" function="walkingarea">
        <lane id=":109_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.58" width="4.00" shape="602.32,1098.60 600.95,1100.06 610.50,1115.05 612.22,1114.03 610.33,1110.58 609.06,1107.92 608.02,1105.71 606.82,1103.64 605.05,1101.38"/>
    </edge>
    <edge id=":109_w1" function="walkingarea">
        <lane id=":109_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.58" width="4.00" shape="620.47,1109.12 622.19,1108.10 625.70,1100.17 624.09,1098.99 622.51,1101.29 621.33,1103.35 620.53,1105.16 620.12,1106.73 620.10,1108.05"/>
    </edge>
    <edge id=":109_w2" function="walkingarea">
        <lane id=":109_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="618.92,1095.22 617.30,1094.04 610.28,1090.15 608.90,1091.61 611.27,1093.67 613.35,1095.15 615.16,1096.04 616.69,1096.35 617.94,1096.08"/>
    </edge>
    <edge id=":115_0" function="internal">
        <lane id=":115_0_0" index="0" disallow="pedestrian" speed="11.38" length="8.92" shape="1055.77,587.17 1053.92,587.07 1051.30,587.73 1047.91,589.15 1047.30,589.47"/>
    </edge>
    <edge id=":115_1" function="internal">
        <lane id=":115_1_0" index="0" disallow="pedestrian" speed="8.96" length="3.75" shape="1055.77,587.17 1052.32,585.68"/>
    </edge>
    <edge id=":115_6" function="internal">
        <lane id=":115_6_0" index="0" disallow="pedestrian" speed="11.38" length="4.00" shape="1047.30,589.47 1043.75,591.33"/>
    </edge>
    <edge id=":115_7" function="internal">
        <lane id=":115_7_0" index="0" disallow="pedestrian" speed="8.96" length="10.03" shape="1052.32,585.68 1051.90,585.50 1049.15,583.39 1047.51,580.83 1046.97,577.82"/>
    </edge>
    <edge id=":115_2" function="internal">
        <lane id=":115_2_0" index="0" disallow="pedestrian" speed="7.62" length="9.73" shape="1050.17,577.84 1050.57,579.78 1051.81,581.47 1053.87,582.92 1056.76,584.13"/>
    </edge>
    <edge id=":115_3" function="internal">
        <lane id=":115_3_0" index="0" disallow="pedestrian" speed="10.09" length="13.99" shape="1050.17,577.84 1049.66,580.84 1048.16,583.62 1045.66,586.19 1042.18,588.54"/>
    </edge>
    <edge id=":115_4" function="internal">
        <lane id=":115_4_0" index="0" disallow="pedestrian" speed="8.16" length="4.89" shape="1040.61,585.76 1041.98,584.60 1042.96,582.89 1043.25,581.80"/>
    </edge>
    <edge id=":115_5" function="internal">
        <lane id=":115_5_0" index="0" disallow="pedestrian" speed="12.89" length="16.72" shape="1040.61,585.76 1044.53,584.01 1048.53,583.16 1052.60,583.20 1056.76,584.13"/>
    </edge>
    <edge id=":115_8" function="internal">
        <lane id=":115_8_0" index="0" disallow="pedestrian" speed="8.16" length="4.05" shape="1043.25,581.80 1043.56,580.62 1043.77,577.80"/>
    </edge>
    <edge id=":115_c0" function="crossing" crossingEdges="250 -250">
        <lane id=":115_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1055.36,581.99 1053.37,588.07" outlineShape="1057.26,582.61 1055.27,588.69 1055.24,588.79 1054.34,588.60 1053.07,588.81 1051.45,589.33 1050.75,589.62 1053.62,580.86 1054.20,581.28 1055.58,581.97"/>
    </edge>
    <edge id=":115_c1" function="crossing" crossingEdges="258 -258">
        <lane id=":115_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1042.16,579.80 1051.76,579.85" outlineShape="1042.07,577.80 1051.87,577.85 1051.92,578.80 1052.37,579.69 1053.13,580.52 1054.20,581.28 1055.36,581.87 1041.64,581.79 1041.90,580.86 1042.10,579.44"/>
    </edge>
    <edge id=":115_c2" function="crossing" crossingEdges="-116 116">
        <lane id=":115_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1046.28,591.74 1041.56,583.38" outlineShape="1044.59,592.81 1039.77,584.28 1040.53,583.82 1041.11,583.05 1041.57,582.07 1041.90,580.86 1042.00,580.09 1048.08,590.85 1047.19,591.29"/>
    </edge>
    <edge id=":115_w0" function="walkingarea">
        <lane id=":115_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.01" width="4.00" shape="1044.54,592.73 1045.52,594.47 1054.65,590.59 1055.27,588.69 1054.34,588.60 1053.07,588.81 1051.45,589.33 1049.49,590.15 1047.19,591.29"/>
    </edge>
    <edge id=":115_w1" function="walkingarea">
        <lane id=":115_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.29" width="4.00" shape="1057.26,582.61 1057.88,580.71 1053.77,577.86 1051.77,577.85 1051.92,578.80 1052.37,579.69 1053.13,580.52 1054.20,581.28 1055.58,581.97"/>
    </edge>
    <edge id=":115_w2" function="walkingarea">
        <lane id=":115_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.06" width="4.00" shape="1042.17,577.80 1040.17,577.79 1038.84,582.62 1039.82,584.36 1040.53,583.82 1041.11,583.05 1041.57,582.07 1041.90,580.86 1042.10,579.44"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="8.68" length="7.05" shape="603.63,590.92 601.65,590.15 599.25,590.18 596.83,590.90"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.13" shape="603.63,590.92 597.96,586.85 594.52,583.50 591.60,579.60 587.50,573.88"/>
        <lane id=":2_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.13" shape="605.39,588.25 600.00,584.37 596.73,581.16 593.97,577.43 590.07,571.97"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="pedestrian" speed="9.84" length="4.03" shape="605.39,588.25 602.70,585.25"/>
    </edge>
    <edge id=":2_15" function="internal">
        <lane id=":2_15_0" index="0" disallow="pedestrian" speed="8.68" length="4.02" shape="596.83,590.90 596.44,591.01 593.22,592.65"/>
    </edge>
    <edge id=":2_16" function="internal">
        <lane id=":2_16_0" index="0" disallow="pedestrian" speed="9.84" length="16.90" shape="602.70,585.25 601.93,581.08 603.09,575.74 606.18,569.24"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="pedestrian" speed="8.70" length="11.11" shape="608.96,570.82 606.37,576.09 605.20,580.30 605.27,581.17"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="pedestrian" speed="13.89" length="26.87" shape="608.96,570.82 606.03,576.93 603.57,582.41 599.86,587.56 593.22,592.65"/>
        <lane id=":2_5_1" index="1" disallow="pedestrian" speed="13.89" length="26.87" shape="608.96,570.82 605.71,576.54 602.57,581.15 598.28,585.36 591.58,589.90"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" disallow="pedestrian" speed="9.10" length="5.80" shape="608.96,570.82 605.42,575.42"/>
    </edge>
    <edge id=":2_17" function="internal">
        <lane id=":2_17_0" index="0" disallow="pedestrian" speed="8.70" length="5.01" shape="605.27,581.17 605.46,583.46 607.15,585.58"/>
    </edge>
    <edge id=":2_18" function="internal">
        <lane id=":2_18_0" index="0" disallow="pedestrian" speed="9.10" length="18.72" shape="605.42,575.42 604.56,576.52 599.95,578.61 595.12,577.09 590.07,571.97"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" disallow="pedestrian" speed="6.20" length="6.40" shape="595.20,568.14 597.39,570.37 599.49,571.03 600.48,570.58"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" disallow="pedestrian" speed="13.89" length="21.44" shape="595.20,568.14 598.56,573.67 600.41,577.97 602.65,581.72 607.15,585.58"/>
    </edge>
    <edge id=":2_10" function="internal">
        <lane id=":2_10_0" index="0" disallow="pedestrian" speed="9.71" length="7.23" shape="592.64,570.05 596.29,576.29"/>
    </edge>
    <edge id=":2_19" function="internal">
        <lane id=":2_19_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="600.48,570.58 601.49,570.12 603.40,567.65"/>
    </edge>
    <edge id=":2_20" function="internal">
        <lane id=":2_20_0" index="0" disallow="pedestrian" speed="9.71" length="15.86" shape="596.29,576.29 597.33,581.68 595.76,586.21 591.58,589.90"/>
    </edge>
    <edge id=":2_11" function="internal">
        <lane id=":2_11_0" index="0" disallow="pedestrian" speed="7.95" length="11.09" shape="589.95,587.15 591.73,585.17 591.91,582.30 590.50,578.53 589.67,577.25"/>
    </edge>
    <edge id=":2_12" function="internal">
        <lane id=":2_12_0" index="0" disallow="pedestrian" speed="13.89" length="24.36" shape="589.95,587.15 594.85,583.39 597.70,579.34 600.03,574.32 603.40,567.65"/>
        <lane id=":2_12_1" index="1" disallow="pedestrian" speed="13.89" length="24.36" shape="589.95,587.15 595.27,583.67 599.04,580.21 602.32,575.74 606.18,569.24"/>
    </edge>
    <edge id=":2_14" function="internal">
        <lane id=":2_14_0" index="0" disallow="pedestrian" speed="11.01" length="4.89" shape="589.95,587.15 594.35,585.01"/>
    </edge>
    <edge id=":2_21" function="internal">
        <lane id=":2_21_0" index="0" disallow="pedestrian" speed="7.95" length="4.01" shape="589.67,577.25 587.50,573.88"/>
    </edge>
    <edge id=":2_22" function="internal">
        <lane id=":2_22_0" index="0" disallow="pedestrian" speed="11.01" length="13.34" shape="594.35,585.01 594.89,584.75 599.40,583.69 603.49,583.97 607.15,585.58"/>
    </edge>
    <edge id=":2_c0" function="crossing" crossingEdges="-3 3">
        <lane id=":2_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="606.37,583.14 601.08,591.15" outlineShape="608.04,584.24 602.75,592.25 601.75,591.80 600.57,591.65 599.21,591.80 598.40,592.03 599.41,590.05 604.70,582.04 606.80,580.43 606.71,581.79 607.11,583.24"/>
    </edge>
    <edge id=":2_c1" function="crossing" crossingEdges="25 -25">
        <lane id=":2_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="601.02,568.59 609.36,573.35" outlineShape="602.01,566.85 610.35,571.62 608.65,574.82 608.51,575.17 608.36,575.09 600.03,570.33 598.44,568.95 599.38,569.13 600.28,568.84 601.16,568.08"/>
    </edge>
    <edge id=":2_c2" function="crossing" crossingEdges="23 -23">
        <lane id=":2_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="587.41,576.44 597.68,568.79" outlineShape="586.22,574.83 596.49,567.19 597.48,568.31 598.44,568.95 599.38,569.13 600.28,568.84 598.87,570.40 588.61,578.04 588.44,578.16 588.12,577.58"/>
    </edge>
    <edge id=":2_c3" function="crossing" crossingEdges="41 -41">
        <lane id=":2_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="595.75,593.00 590.85,584.75" outlineShape="594.04,594.02 589.13,585.77 589.08,585.69 589.13,585.77 590.06,584.87 590.42,583.60 590.24,582.17 592.57,583.73 597.47,591.98 597.64,592.26 595.94,592.99"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="594.04,594.02 595.06,595.74 601.65,593.92 602.75,592.25 601.75,591.80 600.57,591.65 599.21,591.80 597.67,592.24 595.94,592.99"/>
    </edge>
    <edge id=":2_w1" function="walkingarea">
        <lane id=":2_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.07" width="4.00" shape="608.04,584.24 609.14,582.57 612.09,572.61 610.35,571.62 608.65,574.82 607.48,577.59 606.83,579.91 606.71,581.79 607.11,583.24"/>
    </edge>
    <edge id=":2_w2" function="walkingarea">
        <lane id=":2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="602.01,566.85 600.28,565.86 598.09,565.99 596.49,567.19 597.48,568.31 598.44,568.95 599.38,569.13 600.28,568.84 601.16,568.08"/>
    </edge>
    <edge id=":2_w3" function="walkingarea">
        <lane id=":2_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.14" width="4.00" shape="586.22,574.83 584.61,576.03 588.11,584.05 589.13,585.77 590.06,584.87 590.42,583.60 590.22,581.96 589.45,579.95 588.12,577.58"/>
    </edge>
    <edge id=":20_0" function="internal">
        <lane id=":20_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.01" shape="919.08,758.23 913.67,760.10 910.58,762.75 907.70,765.99 902.95,769.60"/>
        <lane id=":20_0_1" index="1" disallow="pedestrian" speed="13.89" length="20.01" shape="919.08,758.23 913.42,759.66 909.77,761.37 906.34,763.66 901.34,766.84"/>
    </edge>
    <edge id=":20_2" function="internal">
        <lane id=":20_2_0" index="0" disallow="pedestrian" speed="13.89" length="19.68" shape="919.08,758.23 913.48,758.74 909.64,757.81 905.95,755.77 900.78,752.96"/>
    </edge>
    <edge id=":20_3" function="internal">
        <lane id=":20_3_0" index="0" disallow="pedestrian" speed="13.89" length="16.64" shape="903.54,747.18 907.61,749.50 910.48,751.32 913.46,752.26 917.87,751.95"/>
        <lane id=":20_3_1" index="1" disallow="pedestrian" speed="13.89" length="16.64" shape="902.16,750.07 906.78,752.64 910.06,754.57 913.47,755.50 918.48,755.09"/>
    </edge>
    <edge id=":20_5" function="internal">
        <lane id=":20_5_0" index="0" disallow="pedestrian" speed="8.54" length="6.86" shape="902.16,750.07 907.87,753.88"/>
    </edge>
    <edge id=":20_8" function="internal">
        <lane id=":20_8_0" index="0" disallow="pedestrian" speed="8.54" length="16.91" shape="907.87,753.88 909.63,757.94 907.46,762.26 901.34,766.84"/>
    </edge>
    <edge id=":20_6" function="internal">
        <lane id=":20_6_0" index="0" disallow="pedestrian" speed="6.18" length="11.70" shape="899.73,764.07 902.56,761.90 903.45,759.80 902.39,757.78 899.40,755.84"/>
    </edge>
    <edge id=":20_7" function="internal">
        <lane id=":20_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.99" shape="899.73,764.07 904.87,760.82 908.52,758.43 912.46,756.61 918.48,755.09"/>
    </edge>
    <edge id=":20_c0" function="crossing" crossingEdges="61 -61">
        <lane id=":20_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="915.61,750.75 917.42,760.18" outlineShape="917.57,750.38 919.38,759.80 915.53,760.93 913.54,750.58 914.62,750.71"/>
    </edge>
    <edge id=":20_c1" function="crossing" crossingEdges="-21 21">
        <lane id=":20_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="900.51,758.15 906.03,746.60" outlineShape="898.66,757.38 904.23,745.74 906.95,747.24 907.71,747.74 907.84,747.47 902.31,759.01 901.14,760.73 901.37,759.89 901.05,759.00 900.16,758.13"/>
    </edge>
    <edge id=":20_c2" function="crossing" crossingEdges="57 -57">
        <lane id=":20_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="905.48,769.98 900.65,761.68" outlineShape="903.75,770.99 898.92,762.69 898.87,762.60 898.92,762.69 900.30,761.73 901.12,760.80 901.37,759.89 901.07,759.06 902.38,760.68 907.21,768.98 907.04,768.68"/>
    </edge>
    <edge id=":20_w0" function="walkingarea">
        <lane id=":20_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.21" width="4.00" shape="903.75,770.99 904.76,772.72 919.76,761.77 919.38,759.80 915.53,760.93 912.98,762.43 911.14,764.26 909.40,766.34 907.14,768.61"/>
    </edge>
    <edge id=":20_w1" function="walkingarea">
        <lane id=":20_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.76" width="4.00" shape="917.57,750.38 917.20,748.41 905.09,743.94 904.23,745.74 906.95,747.24 908.98,748.59 910.69,749.70 912.45,750.44 914.62,750.71"/>
    </edge>
    <edge id=":20_w2" function="walkingarea">
        <lane id=":20_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="898.70,757.29 897.84,759.09 897.92,760.96 898.92,762.69 900.30,761.73 901.12,760.80 901.37,759.89 901.05,759.00 900.16,758.13"/>
    </edge>
    <edge id=":22_0" function="internal">
        <lane id=":22_0_0" index="0" disallow="pedestrian" speed="6.22" length="1.08" shape="545.59,517.56 544.84,516.78"/>
    </edge>
    <edge id=":22_1" function="internal">
        <lane id=":22_1_0" index="0" disallow="pedestrian" speed="11.72" length="21.31" shape="548.15,515.65 543.39,510.70 538.07,507.92 532.22,507.32 529.74,507.93"/>
    </edge>
    <edge id=":22_6" function="internal">
        <lane id=":22_6_0" index="0" disallow="pedestrian" speed="6.22" length="11.55" shape="544.84,516.78 542.86,514.68 540.61,514.01 538.85,515.55 537.57,519.31"/>
    </edge>
    <edge id=":22_7" function="internal">
        <lane id=":22_7_0" index="0" disallow="pedestrian" speed="11.72" length="4.04" shape="529.74,507.93 525.82,508.89"/>
    </edge>
    <edge id=":22_2" function="internal">
        <lane id=":22_2_0" index="0" disallow="pedestrian" speed="13.07" length="27.68" shape="524.63,505.92 533.44,503.49 541.15,503.67 547.76,506.45 550.39,509.00"/>
    </edge>
    <edge id=":22_3" function="internal">
        <lane id=":22_3_0" index="0" disallow="pedestrian" speed="8.59" length="6.30" shape="524.63,505.92 530.86,505.00"/>
    </edge>
    <edge id=":22_8" function="internal">
        <lane id=":22_8_0" index="0" disallow="pedestrian" speed="13.07" length="4.05" shape="550.39,509.00 553.29,511.83"/>
    </edge>
    <edge id=":22_9" function="internal">
        <lane id=":22_9_0" index="0" disallow="pedestrian" speed="8.59" length="17.69" shape="530.86,505.00 531.01,504.97 535.51,507.39 537.81,512.41 537.57,519.31"/>
    </edge>
    <edge id=":22_4" function="internal">
        <lane id=":22_4_0" index="0" disallow="pedestrian" speed="6.79" length="4.70" shape="531.31,517.97 531.89,513.31"/>
    </edge>
    <edge id=":22_5" function="internal">
        <lane id=":22_5_0" index="0" disallow="pedestrian" speed="8.05" length="18.15" shape="534.44,518.64 537.02,512.91 541.20,509.89 546.07,510.01 547.50,511.16"/>
    </edge>
    <edge id=":22_10" function="internal">
        <lane id=":22_10_0" index="0" disallow="pedestrian" speed="6.79" length="9.71" shape="531.89,513.31 531.95,512.79 531.25,509.54 529.21,508.25 525.82,508.89"/>
    </edge>
    <edge id=":22_11" function="internal">
        <lane id=":22_11_0" index="0" disallow="pedestrian" speed="8.05" length="4.13" shape="547.50,511.16 550.72,513.74"/>
    </edge>
    <edge id=":22_c0" function="crossing" crossingEdges="-23 23">
        <lane id=":22_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="553.38,509.27 543.11,516.92" outlineShape="554.57,510.88 544.30,518.52 543.10,517.12 542.03,516.36 541.09,516.23 540.41,516.66 541.91,515.31 552.18,507.67 551.86,507.91"/>
    </edge>
    <edge id=":22_c1" function="crossing" crossingEdges="-91 91">
        <lane id=":22_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="528.27,509.64 525.90,503.69" outlineShape="526.41,510.38 524.04,504.44 527.12,501.37 523.30,502.58 524.04,504.44 527.76,502.95 530.13,508.90 529.91,511.13 529.15,510.24 527.99,509.99"/>
    </edge>
    <edge id=":22_c2" function="crossing" crossingEdges="-65 65">
        <lane id=":22_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="539.55,517.69 530.16,515.68" outlineShape="539.13,519.65 529.74,517.64 530.21,514.83 530.24,513.66 530.58,513.73 539.97,515.74 541.90,516.34 541.09,516.23 540.30,516.73 539.65,517.87"/>
    </edge>
    <edge id=":22_w0" function="walkingarea">
        <lane id=":22_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="539.13,519.65 541.09,520.07 542.70,519.71 544.30,518.52 543.10,517.12 542.03,516.36 541.09,516.23 540.30,516.73 539.65,517.87"/>
    </edge>
    <edge id=":22_w1" function="walkingarea">
        <lane id=":22_w1_0" index="0" allow="pedestrian" speed="2.78" length="20.90" width="4.00" shape="554.57,510.88 556.18,509.68 552.04,505.15 547.37,501.96 542.15,500.11 536.41,499.60 530.12,500.42 523.30,502.58 524.04,504.44 530.40,502.42 536.25,501.63 541.60,502.09 546.43,503.78 550.75,506.71"/>
    </edge>
    <edge id=":22_w2" function="walkingarea">
        <lane id=":22_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.10" width="4.00" shape="526.41,510.38 527.15,512.24 527.79,517.22 529.74,517.64 530.21,514.83 530.26,512.66 529.91,511.13 529.15,510.24 527.99,509.99"/>
    </edge>
    <edge id=":222_0" function="internal">
        <lane id=":222_0_0" index="0" disallow="pedestrian" speed="6.23" length="6.00" shape="643.39,330.23 642.47,327.41 640.93,325.89 640.07,325.79"/>
    </edge>
    <edge id=":222_1" function="internal">
        <lane id=":222_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.74" shape="643.39,330.23 642.61,325.92 642.10,322.97 641.74,320.00 641.41,315.63"/>
    </edge>
    <edge id=":222_7" function="internal">
        <lane id=":222_7_0" index="0" disallow="pedestrian" speed="6.23" length="4.27" shape="640.07,325.79 638.78,325.65 636.01,326.71"/>
    </edge>
    <edge id=":222_2" function="internal">
        <lane id=":222_2_0" index="0" disallow="pedestrian" speed="13.89" length="14.22" shape="647.79,315.21 648.11,319.37 648.46,322.20 648.95,325.01 649.70,329.11"/>
        <lane id=":222_2_1" index="1" disallow="pedestrian" speed="13.89" length="14.22" shape="644.60,315.42 644.93,319.68 645.28,322.58 645.78,325.47 646.55,329.67"/>
    </edge>
    <edge id=":222_4" function="internal">
        <lane id=":222_4_0" index="0" disallow="pedestrian" speed="9.94" length="3.09" shape="644.60,315.42 644.22,318.49"/>
    </edge>
    <edge id=":222_8" function="internal">
        <lane id=":222_8_0" index="0" disallow="pedestrian" speed="9.94" length="11.85" shape="644.22,318.49 642.66,321.40 639.92,324.13 636.01,326.71"/>
    </edge>
    <edge id=":222_5" function="internal">
        <lane id=":222_5_0" index="0" disallow="pedestrian" speed="8.72" length="11.33" shape="634.46,323.91 637.60,321.89 639.81,319.84 641.08,317.76 641.41,315.63"/>
    </edge>
    <edge id=":222_6" function="internal">
        <lane id=":222_6_0" index="0" disallow="pedestrian" speed="7.80" length="16.80" shape="634.46,323.91 638.99,322.18 642.52,322.56 645.04,325.06 646.55,329.67"/>
    </edge>
    <edge id=":222_c0" function="crossing" crossingEdges="-223 223">
        <lane id=":222_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="650.92,326.86 641.47,328.54" outlineShape="651.27,328.83 641.82,330.51 641.45,329.13 640.89,328.14 640.14,327.55 639.21,327.34 641.12,326.57 650.57,324.89 650.74,325.93"/>
    </edge>
    <edge id=":222_c1" function="crossing" crossingEdges="267 -267">
        <lane id=":222_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="639.94,317.74 649.52,317.11" outlineShape="639.81,315.74 649.49,315.10 649.60,318.05 649.70,319.10 637.50,319.90 638.39,319.06 639.22,317.94 639.70,316.83"/>
    </edge>
    <edge id=":222_c2" function="crossing" crossingEdges="265 -265">
        <lane id=":222_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="638.53,327.14 635.44,321.54" outlineShape="636.78,328.11 633.69,322.51 633.64,322.42 633.69,322.51 635.62,321.34 637.04,320.30 637.19,320.57 640.28,326.17 640.89,328.14 640.14,327.55 639.21,327.34 638.09,327.53"/>
    </edge>
    <edge id=":222_w0" function="walkingarea">
        <lane id=":222_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="636.78,328.11 637.75,329.86 639.85,330.86 641.82,330.51 641.45,329.13 640.89,328.14 640.14,327.55 639.21,327.34 638.09,327.53"/>
    </edge>
    <edge id=":222_w1" function="walkingarea">
        <lane id=":222_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.63" width="4.00" shape="651.27,328.83 653.24,328.48 651.38,314.98 649.39,315.11 649.60,318.05 649.81,320.22 650.05,322.01 650.35,323.78 650.74,325.93"/>
    </edge>
    <edge id=":222_w2" function="walkingarea">
        <lane id=":222_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.48" width="4.00" shape="639.81,315.74 637.81,315.87 632.72,320.76 633.69,322.51 635.62,321.34 637.18,320.20 638.39,319.06 639.22,317.94 639.70,316.83"/>
    </edge>
    <edge id=":225_0" function="internal">
        <lane id=":225_0_0" index="0" disallow="pedestrian" speed="13.89" length="22.10" shape="483.52,411.00 478.30,414.42 474.51,417.36 470.30,419.71 463.81,421.37"/>
        <lane id=":225_0_1" index="1" disallow="pedestrian" speed="13.89" length="22.10" shape="483.52,411.00 478.16,413.94 474.11,415.80 469.72,417.07 463.32,418.20"/>
    </edge>
    <edge id=":225_2" function="internal">
        <lane id=":225_2_0" index="0" disallow="pedestrian" speed="8.54" length="18.40" shape="483.52,411.00 478.21,413.19 473.92,413.33 470.64,411.41 468.38,407.44"/>
    </edge>
    <edge id=":225_3" function="internal">
        <lane id=":225_3_0" index="0" disallow="pedestrian" speed="6.34" length="5.33" shape="474.42,405.32 475.67,407.72 477.35,409.00 477.86,409.04"/>
    </edge>
    <edge id=":225_4" function="internal">
        <lane id=":225_4_0" index="0" disallow="pedestrian" speed="8.21" length="17.10" shape="471.40,406.38 472.22,410.88 471.14,414.35 468.17,416.79 463.32,418.20"/>
    </edge>
    <edge id=":225_7" function="internal">
        <lane id=":225_7_0" index="0" disallow="pedestrian" speed="6.34" length="4.29" shape="477.86,409.04 479.45,409.16 481.97,408.20"/>
    </edge>
    <edge id=":225_5" function="internal">
        <lane id=":225_5_0" index="0" disallow="pedestrian" speed="6.76" length="11.22" shape="462.83,415.04 466.10,414.11 468.12,412.54 468.88,410.31 468.38,407.44"/>
    </edge>
    <edge id=":225_6" function="internal">
        <lane id=":225_6_0" index="0" disallow="pedestrian" speed="13.89" length="20.51" shape="462.83,415.04 468.76,414.01 472.83,412.86 476.68,411.10 481.97,408.20"/>
    </edge>
    <edge id=":225_c0" function="crossing" crossingEdges="-265 265">
        <lane id=":225_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="479.45,407.77 482.55,413.37" outlineShape="481.15,406.72 484.30,412.40 480.89,414.50 480.80,414.34 477.70,408.74 477.06,406.73 477.16,406.85 477.97,407.36 478.92,407.52 479.99,407.33"/>
    </edge>
    <edge id=":225_c1" function="crossing" crossingEdges="276 -276">
        <lane id=":225_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="467.53,409.86 476.59,406.68" outlineShape="466.78,408.00 476.03,404.76 476.48,406.00 477.16,406.85 477.97,407.36 478.92,407.52 479.07,407.49 477.26,408.57 468.20,411.74 466.05,412.12 466.60,411.63 467.11,410.61 467.20,409.39"/>
    </edge>
    <edge id=":225_c2" function="crossing" crossingEdges="-226 226">
        <lane id=":225_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="466.03,422.64 464.56,413.15" outlineShape="464.06,422.95 462.59,413.46 464.34,413.05 465.68,412.44 466.38,411.83 467.97,422.11"/>
    </edge>
    <edge id=":225_w0" function="walkingarea">
        <lane id=":225_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.78" width="4.00" shape="464.06,422.95 464.36,424.92 468.73,423.93 472.23,422.53 475.24,420.78 478.15,418.76 481.36,416.53 485.26,414.15 484.30,412.40 480.11,414.98 477.12,417.20 474.66,419.09 472.10,420.66 468.78,421.94"/>
    </edge>
    <edge id=":225_w1" function="walkingarea">
        <lane id=":225_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="481.20,406.80 480.23,405.05 477.82,404.13 475.93,404.79 476.48,406.00 477.16,406.85 477.97,407.36 478.92,407.52 479.99,407.33"/>
    </edge>
    <edge id=":225_w2" function="walkingarea">
        <lane id=":225_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.19" width="4.00" shape="466.87,407.97 464.99,408.63 462.28,411.48 462.59,413.46 464.34,413.05 465.68,412.44 466.60,411.63 467.11,410.61 467.20,409.39"/>
    </edge>
    <edge id=":229_0" function="internal">
        <lane id=":229_0_0" index="0" disallow="pedestrian" speed="6.23" length="1.21" shape="224.34,593.49 223.43,592.69"/>
    </edge>
    <edge id=":229_1" function="internal">
        <lane id=":229_1_0" index="0" disallow="pedestrian" speed="12.58" length="20.01" shape="224.34,593.49 219.71,589.58 214.49,587.36 208.69,586.82 206.28,587.26"/>
    </edge>
    <edge id=":229_2" function="internal">
        <lane id=":229_2_0" index="0" disallow="pedestrian" speed="13.89" length="26.87" shape="224.34,593.49 219.59,589.05 214.98,585.81 209.77,582.25 203.23,576.88"/>
        <lane id=":229_2_1" index="1" disallow="pedestrian" speed="13.89" length="26.87" shape="224.34,593.49 219.93,588.68 216.05,584.62 211.58,580.25 205.39,574.51"/>
    </edge>
    <edge id=":229_4" function="internal">
        <lane id=":229_4_0" index="0" disallow="pedestrian" speed="10.02" length="7.02" shape="224.34,593.49 220.18,588.13 220.09,587.92"/>
    </edge>
    <edge id=":229_21" function="internal">
        <lane id=":229_21_0" index="0" disallow="pedestrian" speed="6.23" length="11.65" shape="223.43,592.69 221.27,590.82 218.95,590.37 217.39,592.15 216.58,596.13"/>
    </edge>
    <edge id=":229_22" function="internal">
        <lane id=":229_22_0" index="0" disallow="pedestrian" speed="12.58" length="4.03" shape="206.28,587.26 202.32,587.97"/>
    </edge>
    <edge id=":229_23" function="internal">
        <lane id=":229_23_0" index="0" disallow="pedestrian" speed="10.02" length="13.40" shape="220.09,587.92 218.02,583.33 217.85,579.08 219.67,575.39"/>
    </edge>
    <edge id=":229_5" function="internal">
        <lane id=":229_5_0" index="0" disallow="pedestrian" speed="8.88" length="11.82" shape="222.14,577.43 220.97,580.05 221.35,583.24 223.26,587.00 224.21,588.19"/>
    </edge>
    <edge id=":229_6" function="internal">
        <lane id=":229_6_0" index="0" disallow="pedestrian" speed="13.89" length="16.07" shape="222.14,577.43 218.76,582.16 217.33,585.96 216.92,590.17 216.81,592.14"/>
    </edge>
    <edge id=":229_7" function="internal">
        <lane id=":229_7_0" index="0" disallow="pedestrian" speed="13.89" length="22.95" shape="222.14,577.43 217.70,581.93 213.43,584.52 208.56,586.20 202.32,587.97"/>
    </edge>
    <edge id=":229_8" function="internal">
        <lane id=":229_8_0" index="0" disallow="pedestrian" speed="9.08" length="4.06" shape="222.14,577.43 218.91,579.89"/>
    </edge>
    <edge id=":229_24" function="internal">
        <lane id=":229_24_0" index="0" disallow="pedestrian" speed="8.88" length="4.01" shape="224.21,588.19 226.70,591.33"/>
    </edge>
    <edge id=":229_25" function="internal">
        <lane id=":229_25_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="216.81,592.14 216.58,596.13"/>
    </edge>
    <edge id=":229_26" function="internal">
        <lane id=":229_26_0" index="0" disallow="pedestrian" speed="9.08" length="15.20" shape="218.91,579.89 215.04,580.22 210.53,578.43 205.39,574.51"/>
    </edge>
    <edge id=":229_9" function="internal">
        <lane id=":229_9_0" index="0" disallow="pedestrian" speed="7.82" length="8.99" shape="207.54,572.15 211.47,575.24 214.80,576.81 215.11,576.81"/>
    </edge>
    <edge id=":229_10" function="internal">
        <lane id=":229_10_0" index="0" disallow="pedestrian" speed="13.89" length="27.12" shape="207.54,572.15 212.70,576.95 217.36,581.50 221.90,586.17 226.70,591.33"/>
    </edge>
    <edge id=":229_11" function="internal">
        <lane id=":229_11_0" index="0" disallow="pedestrian" speed="13.89" length="6.68" shape="207.54,572.15 211.96,577.16"/>
    </edge>
    <edge id=":229_12" function="internal">
        <lane id=":229_12_0" index="0" disallow="pedestrian" speed="8.51" length="5.10" shape="207.54,572.15 210.76,576.10"/>
    </edge>
    <edge id=":229_27" function="internal">
        <lane id=":229_27_0" index="0" disallow="pedestrian" speed="7.82" length="5.01" shape="215.11,576.81 217.53,576.86 219.67,575.39"/>
    </edge>
    <edge id=":229_28" function="internal">
        <lane id=":229_28_0" index="0" disallow="pedestrian" speed="13.89" length="19.90" shape="211.96,577.16 214.94,582.82 216.48,589.15 216.58,596.13"/>
    </edge>
    <edge id=":229_29" function="internal">
        <lane id=":229_29_0" index="0" disallow="pedestrian" speed="8.51" length="17.77" shape="210.76,576.10 211.63,577.16 212.12,581.47 209.02,585.07 202.32,587.97"/>
    </edge>
    <edge id=":229_13" function="internal">
        <lane id=":229_13_0" index="0" disallow="pedestrian" speed="6.17" length="7.16" shape="201.40,584.91 204.52,583.51 205.86,581.70 205.58,580.24"/>
    </edge>
    <edge id=":229_14" function="internal">
        <lane id=":229_14_0" index="0" disallow="pedestrian" speed="13.89" length="21.14" shape="201.40,584.91 207.40,583.29 211.74,581.96 215.47,579.73 219.67,575.39"/>
    </edge>
    <edge id=":229_15" function="internal">
        <lane id=":229_15_0" index="0" disallow="pedestrian" speed="13.47" length="6.94" shape="201.40,584.91 208.23,583.68"/>
    </edge>
    <edge id=":229_16" function="internal">
        <lane id=":229_16_0" index="0" disallow="pedestrian" speed="9.11" length="6.07" shape="201.40,584.91 207.39,583.94"/>
    </edge>
    <edge id=":229_30" function="internal">
        <lane id=":229_30_0" index="0" disallow="pedestrian" speed="6.17" length="4.18" shape="205.58,580.24 205.43,579.49 203.23,576.88"/>
    </edge>
    <edge id=":229_31" function="internal">
        <lane id=":229_31_0" index="0" disallow="pedestrian" speed="13.47" length="20.70" shape="208.23,583.68 208.70,583.60 215.35,584.23 221.35,586.81 226.70,591.33"/>
    </edge>
    <edge id=":229_32" function="internal">
        <lane id=":229_32_0" index="0" disallow="pedestrian" speed="9.11" length="18.01" shape="207.39,583.94 208.55,583.75 213.47,585.24 216.14,589.36 216.58,596.13"/>
    </edge>
    <edge id=":229_17" function="internal">
        <lane id=":229_17_0" index="0" disallow="pedestrian" speed="7.81" length="13.30" shape="213.39,595.87 213.06,591.06 211.11,588.14 207.53,587.11 206.30,587.32"/>
    </edge>
    <edge id=":229_18" function="internal">
        <lane id=":229_18_0" index="0" disallow="pedestrian" speed="13.85" length="18.24" shape="213.39,595.87 213.04,591.29 211.23,586.60 207.96,581.80 206.01,579.77"/>
    </edge>
    <edge id=":229_19" function="internal">
        <lane id=":229_19_0" index="0" disallow="pedestrian" speed="13.89" length="21.96" shape="213.39,595.87 213.83,589.55 214.46,584.78 216.12,580.44 219.67,575.39"/>
    </edge>
    <edge id=":229_20" function="internal">
        <lane id=":229_20_0" index="0" disallow="pedestrian" speed="7.96" length="18.03" shape="213.39,595.87 214.78,589.03 217.46,585.99 221.43,586.76 223.66,588.69"/>
    </edge>
    <edge id=":229_33" function="internal">
        <lane id=":229_33_0" index="0" disallow="pedestrian" speed="7.81" length="4.03" shape="206.30,587.32 202.32,587.97"/>
    </edge>
    <edge id=":229_34" function="internal">
        <lane id=":229_34_0" index="0" disallow="pedestrian" speed="13.85" length="4.01" shape="206.01,579.77 203.23,576.88"/>
    </edge>
    <edge id=":229_35" function="internal">
        <lane id=":229_35_0" index="0" disallow="pedestrian" speed="7.96" length="4.03" shape="223.66,588.69 226.70,591.33"/>
    </edge>
    <edge id=":229_c0" function="crossing" crossingEdges="332 -332">
        <lane id=":229_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="226.54,588.77 221.81,593.09" outlineShape="227.89,590.25 223.16,594.57 223.09,594.63 223.16,594.57 221.79,593.27 220.64,592.60 219.70,592.57 219.08,593.08 220.46,591.62 225.19,587.30 225.34,587.16 225.68,587.64"/>
    </edge>
    <edge id=":229_c1" function="crossing" crossingEdges="-230 230">
        <lane id=":229_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="217.16,575.92 222.09,579.99" outlineShape="218.44,574.37 223.37,578.45 222.67,579.78 222.55,581.36 222.88,582.68 220.82,581.54 215.89,577.46 214.68,575.10 216.18,575.40 217.44,575.16"/>
    </edge>
    <edge id=":229_c2" function="crossing" crossingEdges="278 -278">
        <lane id=":229_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="203.63,579.41 210.10,572.31" outlineShape="202.15,578.06 208.62,570.96 208.69,570.89 208.62,570.96 210.89,572.88 211.75,573.47 211.58,573.66 205.11,580.75 203.44,582.05 203.89,581.25 203.84,580.31 203.25,579.24"/>
    </edge>
    <edge id=":229_c3" function="crossing" crossingEdges="284 -284">
        <lane id=":229_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="204.69,588.93 202.86,582.80" outlineShape="202.78,589.51 200.94,583.37 202.45,582.79 203.43,582.08 203.89,581.25 203.84,580.33 204.77,582.23 206.61,588.36 206.76,588.88 205.75,588.86"/>
    </edge>
    <edge id=":229_c4" function="crossing" crossingEdges="292 -292">
        <lane id=":229_c4_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="218.34,594.27 211.97,593.74" outlineShape="218.18,596.27 211.80,595.73 211.76,593.01 211.36,591.68 212.13,591.75 218.51,592.28 220.50,592.60 219.70,592.57 218.98,593.17 218.47,594.40"/>
    </edge>
    <edge id=":229_w0" function="walkingarea">
        <lane id=":229_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="218.18,596.27 220.17,596.43 221.69,595.92 223.16,594.57 221.79,593.27 220.64,592.60 219.70,592.57 218.98,593.17 218.47,594.40"/>
    </edge>
    <edge id=":229_w1" function="walkingarea">
        <lane id=":229_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.88" width="4.00" shape="227.89,590.25 229.36,588.90 224.91,579.73 223.37,578.45 222.67,579.78 222.55,581.36 223.01,583.20 224.05,585.30 225.68,587.64"/>
    </edge>
    <edge id=":229_w2" function="walkingarea">
        <lane id=":229_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.48" width="4.00" shape="218.44,574.37 216.90,573.10 209.97,569.49 208.62,570.96 210.89,572.88 212.91,574.26 214.68,575.10 216.18,575.40 217.44,575.16"/>
    </edge>
    <edge id=":229_w3" function="walkingarea">
        <lane id=":229_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="202.15,578.06 200.81,579.54 200.37,581.46 200.94,583.37 202.45,582.79 203.43,582.08 203.89,581.25 203.84,580.31 203.25,579.24"/>
    </edge>
    <edge id=":229_w4" function="walkingarea">
        <lane id=":229_w4_0" index="0" allow="pedestrian" speed="2.78" length="6.85" width="4.00" shape="202.78,589.51 203.35,591.42 209.81,595.56 211.80,595.73 211.76,593.01 211.14,590.97 209.93,589.60 208.13,588.89 205.75,588.86"/>
    </edge>
    <edge id=":231_0" function="internal">
        <lane id=":231_0_0" index="0" disallow="pedestrian" speed="9.97" length="11.52" shape="332.08,258.78 331.35,256.56 329.18,254.25 325.55,251.85 324.06,251.12"/>
    </edge>
    <edge id=":231_1" function="internal">
        <lane id=":231_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.30" shape="335.28,258.78 334.92,251.34 333.93,246.02 332.40,241.17 330.46,235.12"/>
    </edge>
    <edge id=":231_6" function="internal">
        <lane id=":231_6_0" index="0" disallow="pedestrian" speed="9.97" length="4.00" shape="324.06,251.12 320.46,249.36"/>
    </edge>
    <edge id=":231_2" function="internal">
        <lane id=":231_2_0" index="0" disallow="pedestrian" speed="13.89" length="25.70" shape="336.60,233.32 338.41,241.06 338.89,246.89 338.69,252.31 338.48,258.78"/>
    </edge>
    <edge id=":231_3" function="internal">
        <lane id=":231_3_0" index="0" disallow="pedestrian" speed="8.07" length="3.15" shape="333.53,234.22 333.78,237.36"/>
    </edge>
    <edge id=":231_7" function="internal">
        <lane id=":231_7_0" index="0" disallow="pedestrian" speed="8.07" length="19.02" shape="333.78,237.36 334.03,240.47 331.87,245.13 327.60,247.38 321.74,246.43"/>
    </edge>
    <edge id=":231_4" function="internal">
        <lane id=":231_4_0" index="0" disallow="pedestrian" speed="6.20" length="8.37" shape="324.30,240.56 328.02,241.68 330.29,241.14 331.04,239.12"/>
    </edge>
    <edge id=":231_5" function="internal">
        <lane id=":231_5_0" index="0" disallow="pedestrian" speed="12.02" length="18.75" shape="323.02,243.49 329.78,246.98 334.62,250.68 337.51,254.62 337.55,254.78"/>
    </edge>
    <edge id=":231_8" function="internal">
        <lane id=":231_8_0" index="0" disallow="pedestrian" speed="6.20" length="4.06" shape="331.04,239.12 331.10,238.96 330.46,235.12"/>
    </edge>
    <edge id=":231_9" function="internal">
        <lane id=":231_9_0" index="0" disallow="pedestrian" speed="12.02" length="4.11" shape="337.55,254.78 338.48,258.78"/>
    </edge>
    <edge id=":231_c0" function="crossing" crossingEdges="-232 232">
        <lane id=":231_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="340.08,256.78 330.48,256.78" outlineShape="340.08,258.78 330.48,258.78 330.18,257.64 329.30,256.43 327.82,255.14 327.27,254.78 340.16,254.78"/>
    </edge>
    <edge id=":231_c1" function="crossing" crossingEdges="334 -334">
        <lane id=":231_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="329.49,237.49 338.70,234.79" outlineShape="328.83,235.60 338.14,232.87 341.01,236.19 340.05,232.30 338.14,232.87 339.26,236.70 330.05,239.41 328.05,239.77 328.82,239.47 329.27,238.65 329.31,237.35"/>
    </edge>
    <edge id=":231_c2" function="crossing" crossingEdges="336 -336">
        <lane id=":231_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="321.66,251.63 326.77,239.89" outlineShape="319.82,250.83 324.94,239.09 326.65,239.69 327.94,239.82 328.82,239.47 329.21,238.75 328.61,240.69 323.49,252.43 323.44,252.53 323.08,252.34"/>
    </edge>
    <edge id=":231_w0" function="walkingarea">
        <lane id=":231_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.29" width="4.00" shape="319.82,250.83 319.02,252.66 328.48,258.78 330.48,258.78 330.18,257.64 329.30,256.43 327.82,255.14 325.74,253.78 323.08,252.34"/>
    </edge>
    <edge id=":231_w1" function="walkingarea">
        <lane id=":231_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.85" width="4.00" shape="340.08,258.78 342.08,258.78 342.13,254.01 342.18,249.60 342.13,245.39 341.83,241.21 341.18,236.90 340.05,232.30 338.14,232.87 339.55,238.21 340.27,242.24 340.48,245.63 340.39,249.06 340.19,253.22"/>
    </edge>
    <edge id=":231_w2" function="walkingarea">
        <lane id=":231_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="328.93,235.58 327.01,236.14 325.74,237.26 324.94,239.09 326.65,239.69 327.94,239.82 328.82,239.47 329.27,238.65 329.31,237.35"/>
    </edge>
    <edge id=":235_0" function="internal">
        <lane id=":235_0_0" index="0" disallow="pedestrian" speed="10.90" length="9.02" shape="865.01,1014.73 863.74,1012.36 862.78,1010.67 861.47,1009.42 859.14,1008.33"/>
    </edge>
    <edge id=":235_1" function="internal">
        <lane id=":235_1_0" index="0" disallow="pedestrian" speed="9.16" length="2.11" shape="867.76,1013.10 867.17,1011.08"/>
    </edge>
    <edge id=":235_7" function="internal">
        <lane id=":235_7_0" index="0" disallow="pedestrian" speed="9.16" length="10.06" shape="867.17,1011.08 867.46,1008.52 868.63,1005.42 870.69,1001.79"/>
    </edge>
    <edge id=":235_2" function="internal">
        <lane id=":235_2_0" index="0" disallow="pedestrian" speed="6.94" length="2.30" shape="873.38,1003.51 872.62,1005.08 872.53,1005.63"/>
    </edge>
    <edge id=":235_3" function="internal">
        <lane id=":235_3_0" index="0" disallow="pedestrian" speed="9.38" length="12.38" shape="873.38,1003.51 870.56,1006.83 867.25,1008.74 863.44,1009.24 863.09,1009.17"/>
    </edge>
    <edge id=":235_8" function="internal">
        <lane id=":235_8_0" index="0" disallow="pedestrian" speed="6.94" length="4.39" shape="872.53,1005.63 872.35,1006.66 872.57,1008.25 873.27,1009.84"/>
    </edge>
    <edge id=":235_9" function="internal">
        <lane id=":235_9_0" index="0" disallow="pedestrian" speed="9.38" length="4.04" shape="863.09,1009.17 859.14,1008.33"/>
    </edge>
    <edge id=":235_4" function="internal">
        <lane id=":235_4_0" index="0" disallow="pedestrian" speed="6.61" length="3.28" shape="861.28,1002.30 863.31,1002.73 864.51,1002.58"/>
    </edge>
    <edge id=":235_5" function="internal">
        <lane id=":235_5_0" index="0" disallow="pedestrian" speed="13.82" length="13.58" shape="861.28,1002.30 865.46,1003.62 868.43,1004.67 870.82,1006.42 873.27,1009.84"/>
        <lane id=":235_5_1" index="1" disallow="pedestrian" speed="12.75" length="13.58" shape="860.21,1005.32 863.78,1006.40 866.34,1007.21 868.41,1008.61 870.52,1011.47"/>
    </edge>
    <edge id=":235_10" function="internal">
        <lane id=":235_10_0" index="0" disallow="pedestrian" speed="6.61" length="4.44" shape="864.51,1002.58 865.11,1002.51 866.67,1001.62 867.99,1000.06"/>
    </edge>
    <edge id=":235_c0" function="crossing" crossingEdges="340 -340">
        <lane id=":235_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="873.63,1007.30 862.61,1013.82" outlineShape="874.65,1009.03 863.63,1015.54 863.55,1015.60 863.63,1015.54 862.84,1014.07 862.26,1012.89 861.77,1012.00 861.60,1012.10 872.61,1005.58 874.56,1004.69 874.32,1005.14 874.07,1005.91 873.97,1006.69 874.04,1007.46 874.27,1008.24"/>
    </edge>
    <edge id=":235_c1" function="crossing" crossingEdges="-264 264">
        <lane id=":235_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="865.57,1000.89 873.65,1006.06" outlineShape="866.64,999.20 874.73,1004.38 874.81,1004.43 874.73,1004.38 874.32,1005.14 874.07,1005.91 873.97,1006.69 874.04,1007.46 874.27,1008.24 874.49,1008.71 872.57,1007.74 864.49,1002.57 862.83,1001.06 863.73,1001.11 864.57,1000.95 865.34,1000.58 866.03,999.99"/>
    </edge>
    <edge id=":235_c2" function="crossing" crossingEdges="-236 236">
        <lane id=":235_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="860.49,1010.51 863.70,1001.46" outlineShape="858.60,1009.84 861.82,1000.79 866.64,999.20 864.96,998.12 862.49,998.91 861.82,1000.79 866.61,999.24 861.96,1012.34 861.74,1011.94 861.07,1011.16 860.08,1010.48"/>
    </edge>
    <edge id=":235_w0" function="walkingarea">
        <lane id=":235_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.44" width="4.00" shape="858.60,1009.84 857.93,1011.72 861.91,1016.56 863.63,1015.54 862.84,1014.07 862.26,1012.89 861.74,1011.94 861.07,1011.16 860.08,1010.48"/>
    </edge>
    <edge id=":235_w1" function="walkingarea">
        <lane id=":235_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.58" width="4.00" shape="874.65,1009.03 876.37,1008.01 876.41,1005.45 874.73,1004.38 874.32,1005.14 874.07,1005.91 873.97,1006.69 874.04,1007.46 874.27,1008.24"/>
    </edge>
    <edge id=":235_w2" function="walkingarea">
        <lane id=":235_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.89" width="4.00" shape="866.64,999.20 864.96,998.12 862.49,998.91 861.82,1000.79 862.81,1001.06 863.73,1001.11 864.57,1000.95 865.34,1000.58 866.03,999.99"/>
    </edge>
    <edge id=":237_0" function="internal">
        <lane id=":237_0_0" index="0" disallow="pedestrian" speed="8.39" length="10.05" shape="314.02,1105.00 312.15,1105.06 310.16,1105.92 308.07,1107.60 305.86,1110.09"/>
    </edge>
    <edge id=":237_1" function="internal">
        <lane id=":237_1_0" index="0" disallow="pedestrian" speed="11.85" length="16.68" shape="314.02,1105.00 309.88,1103.75 306.38,1101.70 303.51,1098.86 301.28,1095.23"/>
    </edge>
    <edge id=":237_2" function="internal">
        <lane id=":237_2_0" index="0" disallow="pedestrian" speed="10.26" length="12.38" shape="304.17,1093.85 305.40,1095.28 307.65,1096.57 310.93,1097.72 315.24,1098.72"/>
    </edge>
    <edge id=":237_3" function="internal">
        <lane id=":237_3_0" index="0" disallow="pedestrian" speed="10.13" length="15.09" shape="304.17,1093.85 305.58,1097.82 305.91,1101.53 305.17,1104.96 303.34,1108.11"/>
    </edge>
    <edge id=":237_4" function="internal">
        <lane id=":237_4_0" index="0" disallow="pedestrian" speed="7.51" length="3.89" shape="298.30,1104.17 299.16,1102.60 299.47,1100.81 299.43,1100.53"/>
    </edge>
    <edge id=":237_5" function="internal">
        <lane id=":237_5_0" index="0" disallow="pedestrian" speed="11.31" length="18.78" shape="298.30,1104.17 301.58,1100.99 305.50,1099.02 310.05,1098.26 315.24,1098.72"/>
        <lane id=":237_5_1" index="1" disallow="pedestrian" speed="10.23" length="15.25" shape="300.82,1106.14 303.45,1103.61 306.63,1102.05 310.36,1101.47 314.63,1101.86"/>
    </edge>
    <edge id=":237_7" function="internal">
        <lane id=":237_7_0" index="0" disallow="pedestrian" speed="7.51" length="4.09" shape="299.43,1100.53 299.21,1098.81 298.39,1096.60"/>
    </edge>
    <edge id=":237_c0" function="crossing" crossingEdges="344 -344">
        <lane id=":237_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="313.58,1096.77 311.75,1106.20" outlineShape="315.54,1097.15 313.72,1106.58 312.79,1106.56 311.80,1106.84 310.73,1107.44 309.60,1108.34 309.23,1108.71 311.64,1096.25 312.81,1096.56"/>
    </edge>
    <edge id=":237_c1" function="crossing" crossingEdges="-238 238">
        <lane id=":237_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="297.80,1099.09 306.48,1094.97" outlineShape="296.94,1097.28 305.62,1093.17 306.19,1093.91 307.20,1094.62 308.64,1095.30 309.69,1095.66 297.80,1101.30 297.86,1100.63 297.75,1099.61 297.44,1098.49"/>
    </edge>
    <edge id=":237_c2" function="crossing" crossingEdges="342 -342">
        <lane id=":237_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="308.35,1109.50 298.27,1101.61" outlineShape="307.12,1111.07 297.04,1103.19 297.50,1102.42 297.78,1101.57 297.86,1100.63 297.75,1099.61 297.44,1098.49 297.40,1098.39 309.86,1108.13 309.60,1108.34 308.39,1109.55"/>
    </edge>
    <edge id=":237_w0" function="walkingarea">
        <lane id=":237_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.73" width="4.00" shape="307.12,1111.07 308.70,1112.30 313.34,1108.54 313.72,1106.58 312.79,1106.56 311.80,1106.84 310.73,1107.44 309.60,1108.34 308.39,1109.55"/>
    </edge>
    <edge id=":237_w1" function="walkingarea">
        <lane id=":237_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.52" width="4.00" shape="315.54,1097.15 315.92,1095.19 307.42,1092.31 305.62,1093.17 306.19,1093.91 307.20,1094.62 308.64,1095.30 310.51,1095.95 312.81,1096.56"/>
    </edge>
    <edge id=":237_w2" function="walkingarea">
        <lane id=":237_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="296.94,1097.28 295.14,1098.14 295.46,1101.96 297.04,1103.19 297.50,1102.42 297.78,1101.57 297.86,1100.63 297.75,1099.61 297.44,1098.49"/>
    </edge>
    <edge id=":239_w0" function="walkingarea">
        <lane id=":239_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="289.98,889.91 291.91,890.45 281.89,887.63 283.82,888.17"/>
    </edge>
    <edge id=":24_0" function="internal">
        <lane id=":24_0_0" index="0" disallow="pedestrian" speed="6.93" length="5.31" shape="675.42,468.29 672.57,467.26 670.29,467.16"/>
    </edge>
    <edge id=":24_1" function="internal">
        <lane id=":24_1_0" index="0" disallow="pedestrian" speed="11.97" length="13.19" shape="675.42,468.29 671.71,465.96 668.83,462.97 666.77,459.32 666.64,458.87"/>
    </edge>
    <edge id=":24_6" function="internal">
        <lane id=":24_6_0" index="0" disallow="pedestrian" speed="6.93" length="4.54" shape="670.29,467.16 670.17,467.16 668.22,467.98 666.73,469.73"/>
    </edge>
    <edge id=":24_7" function="internal">
        <lane id=":24_7_0" index="0" disallow="pedestrian" speed="11.97" length="4.02" shape="666.64,458.87 665.53,455.00"/>
    </edge>
    <edge id=":24_2" function="internal">
        <lane id=":24_2_0" index="0" disallow="pedestrian" speed="10.40" length="8.36" shape="671.83,453.89 672.81,458.34 673.96,461.75 674.06,461.92"/>
    </edge>
    <edge id=":24_3" function="internal">
        <lane id=":24_3_0" index="0" disallow="pedestrian" speed="13.89" length="15.97" shape="668.68,454.44 669.48,459.09 669.64,462.42 668.83,465.59 666.73,469.73"/>
    </edge>
    <edge id=":24_8" function="internal">
        <lane id=":24_8_0" index="0" disallow="pedestrian" speed="10.40" length="4.51" shape="674.06,461.92 675.30,464.10 676.82,465.41"/>
    </edge>
    <edge id=":24_4" function="internal">
        <lane id=":24_4_0" index="0" disallow="pedestrian" speed="12.94" length="12.84" shape="661.17,466.56 663.29,463.34 664.90,461.05 665.73,458.62 665.53,455.00"/>
    </edge>
    <edge id=":24_5" function="internal">
        <lane id=":24_5_0" index="0" disallow="pedestrian" speed="8.35" length="3.31" shape="663.95,468.14 666.05,465.59"/>
    </edge>
    <edge id=":24_9" function="internal">
        <lane id=":24_9_0" index="0" disallow="pedestrian" speed="8.35" length="11.44" shape="666.05,465.59 666.26,465.34 669.17,463.95 672.69,463.97 676.82,465.41"/>
    </edge>
    <edge id=":24_c0" function="crossing" crossingEdges="-42 42">
        <lane id=":24_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="675.71,463.10 672.92,468.86" outlineShape="677.51,463.97 674.72,469.73 673.20,469.10 671.85,468.78 670.75,468.76 674.99,460.01 675.25,460.78 675.95,462.28 676.71,463.35"/>
    </edge>
    <edge id=":24_c1" function="crossing" crossingEdges="223 -223">
        <lane id=":24_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="664.30,457.25 673.76,455.57" outlineShape="663.95,455.28 673.41,453.61 673.97,456.44 674.25,457.52 663.94,459.35 664.18,457.65"/>
    </edge>
    <edge id=":24_c2" function="crossing" crossingEdges="-25 25">
        <lane id=":24_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="669.11,468.79 660.77,464.03" outlineShape="668.12,470.53 659.78,465.76 661.13,463.67 662.06,462.46 661.76,462.29 670.10,467.05 671.82,468.78 670.66,468.76 669.64,469.04 668.80,469.63"/>
    </edge>
    <edge id=":24_w0" function="walkingarea">
        <lane id=":24_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.93" width="4.00" shape="668.12,470.53 669.85,471.52 673.85,471.53 674.72,469.73 673.20,469.10 671.85,468.78 670.66,468.76 669.64,469.04 668.80,469.63"/>
    </edge>
    <edge id=":24_w1" function="walkingarea">
        <lane id=":24_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.81" width="4.00" shape="677.51,463.97 678.39,462.17 675.38,453.26 673.41,453.61 673.97,456.44 674.58,458.83 675.25,460.78 675.95,462.28 676.71,463.35"/>
    </edge>
    <edge id=":24_w2" function="walkingarea">
        <lane id=":24_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.87" width="4.00" shape="663.95,455.28 661.98,455.63 658.04,464.77 659.78,465.76 661.13,463.67 662.32,462.10 663.29,460.77 663.93,459.38 664.18,457.65"/>
    </edge>
    <edge id=":245_0" function="internal">
        <lane id=":245_0_0" index="0" disallow="pedestrian" speed="9.75" length="23.46" shape="114.00,903.90 109.80,899.74 108.35,895.01 109.65,889.70 113.69,883.82"/>
    </edge>
    <edge id=":245_1" function="internal">
        <lane id=":245_1_0" index="0" disallow="pedestrian" speed="6.39" length="5.13" shape="118.50,888.04 117.07,890.24 116.76,892.30 116.92,892.69"/>
        <lane id=":245_1_1" index="1" disallow="pedestrian" speed="7.90" length="10.97" shape="116.09,885.93 113.81,889.44 113.31,892.72 114.59,895.79 114.69,895.89"/>
    </edge>
    <edge id=":245_3" function="internal">
        <lane id=":245_3_0" index="0" disallow="pedestrian" speed="6.39" length="4.29" shape="116.92,892.69 117.56,894.23 119.48,896.02"/>
        <lane id=":245_3_1" index="1" disallow="pedestrian" speed="7.90" length="4.04" shape="114.69,895.89 117.65,898.64"/>
    </edge>
    <edge id=":245_c0" function="crossing" crossingEdges="-246 246">
        <lane id=":245_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="118.75,893.56 111.44,904.07" outlineShape="120.39,894.70 113.08,905.21 108.90,904.23 111.94,906.86 113.03,905.30 109.80,902.93 117.10,892.42 118.62,890.93 118.54,891.14 118.48,892.09 118.77,893.00 119.40,893.88"/>
    </edge>
    <edge id=":245_w0" function="walkingarea">
        <lane id=":245_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.05" width="4.00" shape="112.49,882.77 110.98,881.45 107.26,886.42 105.10,891.10 104.48,895.49 105.42,899.57 107.90,903.36 111.94,906.86 113.08,905.21 109.57,902.16 107.42,898.83 106.63,895.22 107.22,891.34 109.17,887.19"/>
    </edge>
    <edge id=":245_w1" function="walkingarea">
        <lane id=":245_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.52" width="4.00" shape="120.39,894.70 121.53,893.06 121.21,890.42 119.70,889.10 118.95,890.14 118.54,891.14 118.48,892.09 118.77,893.00 119.40,893.88"/>
    </edge>
    <edge id=":247_0" function="internal">
        <lane id=":247_0_0" index="0" disallow="pedestrian" speed="9.88" length="15.51" shape="713.89,1283.51 712.26,1280.22 708.93,1277.97 703.93,1276.78 701.24,1276.71"/>
    </edge>
    <edge id=":247_1" function="internal">
        <lane id=":247_1_0" index="0" disallow="pedestrian" speed="13.89" length="27.48" shape="713.89,1283.51 711.94,1277.31 709.12,1272.35 705.37,1267.04 700.66,1259.78"/>
        <lane id=":247_1_1" index="1" disallow="pedestrian" speed="13.89" length="27.48" shape="713.89,1283.51 712.38,1277.07 710.52,1271.58 707.72,1265.71 703.41,1258.15"/>
    </edge>
    <edge id=":247_3" function="internal">
        <lane id=":247_3_0" index="0" disallow="pedestrian" speed="8.49" length="3.72" shape="713.89,1283.51 713.70,1279.79"/>
    </edge>
    <edge id=":247_15" function="internal">
        <lane id=":247_15_0" index="0" disallow="pedestrian" speed="9.88" length="4.01" shape="701.24,1276.71 697.23,1276.62"/>
    </edge>
    <edge id=":247_16" function="internal">
        <lane id=":247_16_0" index="0" disallow="pedestrian" speed="8.49" length="18.42" shape="713.70,1279.79 713.57,1277.35 715.67,1273.65 720.18,1272.38 727.12,1273.56"/>
    </edge>
    <edge id=":247_4" function="internal">
        <lane id=":247_4_0" index="0" disallow="pedestrian" speed="6.18" length="6.85" shape="726.21,1276.63 722.95,1276.13 720.86,1276.89 720.30,1278.09"/>
    </edge>
    <edge id=":247_5" function="internal">
        <lane id=":247_5_0" index="0" disallow="pedestrian" speed="13.89" length="29.33" shape="726.21,1276.63 719.67,1275.34 713.55,1275.30 706.52,1275.93 697.23,1276.62"/>
        <lane id=":247_5_1" index="1" disallow="pedestrian" speed="13.89" length="29.33" shape="726.21,1276.63 719.67,1274.84 713.54,1273.70 706.46,1273.23 697.08,1273.42"/>
    </edge>
    <edge id=":247_7" function="internal">
        <lane id=":247_7_0" index="0" disallow="pedestrian" speed="13.89" length="10.44" shape="726.21,1276.63 719.66,1274.32 716.64,1272.57"/>
    </edge>
    <edge id=":247_17" function="internal">
        <lane id=":247_17_0" index="0" disallow="pedestrian" speed="6.18" length="4.21" shape="720.30,1278.09 719.92,1278.92 720.16,1282.21"/>
    </edge>
    <edge id=":247_18" function="internal">
        <lane id=":247_18_0" index="0" disallow="pedestrian" speed="13.89" length="19.81" shape="716.64,1272.57 714.03,1271.06 708.79,1265.96 703.41,1258.15"/>
    </edge>
    <edge id=":247_8" function="internal">
        <lane id=":247_8_0" index="0" disallow="pedestrian" speed="13.89" length="23.67" shape="706.16,1256.51 710.24,1262.40 714.96,1267.20 720.51,1270.91 723.39,1272.06"/>
    </edge>
    <edge id=":247_9" function="internal">
        <lane id=":247_9_0" index="0" disallow="pedestrian" speed="13.89" length="29.13" shape="706.16,1256.51 710.09,1262.14 713.96,1267.21 717.43,1273.36 720.16,1282.21"/>
        <lane id=":247_9_1" index="1" disallow="pedestrian" speed="13.89" length="29.13" shape="706.16,1256.51 709.61,1262.29 712.42,1267.68 714.82,1274.06 717.02,1282.86"/>
    </edge>
    <edge id=":247_11" function="internal">
        <lane id=":247_11_0" index="0" disallow="pedestrian" speed="9.12" length="6.08" shape="706.16,1256.51 708.54,1262.11"/>
    </edge>
    <edge id=":247_19" function="internal">
        <lane id=":247_19_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="723.39,1272.06 727.12,1273.56"/>
    </edge>
    <edge id=":247_20" function="internal">
        <lane id=":247_20_0" index="0" disallow="pedestrian" speed="9.12" length="19.65" shape="708.54,1262.11 709.16,1263.57 708.65,1268.74 704.62,1272.03 697.08,1273.42"/>
    </edge>
    <edge id=":247_12" function="internal">
        <lane id=":247_12_0" index="0" disallow="pedestrian" speed="6.18" length="6.82" shape="696.77,1267.03 700.00,1266.43 701.73,1265.02 701.86,1263.72"/>
    </edge>
    <edge id=":247_13" function="internal">
        <lane id=":247_13_0" index="0" disallow="pedestrian" speed="13.89" length="31.31" shape="696.77,1267.03 706.48,1267.35 713.96,1268.96 720.43,1271.24 727.12,1273.56"/>
    </edge>
    <edge id=":247_14" function="internal">
        <lane id=":247_14_0" index="0" disallow="pedestrian" speed="11.37" length="7.76" shape="696.92,1270.23 704.67,1270.70"/>
    </edge>
    <edge id=":247_21" function="internal">
        <lane id=":247_21_0" index="0" disallow="pedestrian" speed="6.18" length="4.21" shape="701.86,1263.72 701.95,1262.81 700.66,1259.78"/>
    </edge>
    <edge id=":247_22" function="internal">
        <lane id=":247_22_0" index="0" disallow="pedestrian" speed="11.37" length="18.41" shape="704.67,1270.70 710.60,1272.96 714.72,1277.02 717.02,1282.86"/>
    </edge>
    <edge id=":247_c0" function="crossing" crossingEdges="349 -349">
        <lane id=":247_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="721.32,1279.92 711.92,1281.87" outlineShape="721.72,1281.88 712.32,1283.83 711.54,1281.93 710.08,1280.42 709.80,1280.27 711.51,1279.91 720.91,1277.97 723.03,1277.91 722.19,1278.34 721.69,1279.15 721.53,1280.33"/>
    </edge>
    <edge id=":247_c1" function="crossing" crossingEdges="353 -353">
        <lane id=":247_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="725.65,1271.46 723.84,1277.60" outlineShape="727.57,1272.03 725.76,1278.16 725.73,1278.26 725.76,1278.16 724.22,1277.85 723.03,1277.91 722.19,1278.34 721.69,1279.15 721.92,1277.03 723.73,1270.89"/>
    </edge>
    <edge id=":247_c2" function="crossing" crossingEdges="-248 248">
        <lane id=":247_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="700.31,1262.32 708.56,1257.41" outlineShape="699.29,1260.60 707.54,1255.69 709.61,1259.12 701.33,1264.04 699.34,1264.78 700.00,1264.09 700.21,1263.17 699.97,1262.00"/>
    </edge>
    <edge id=":247_c3" function="crossing" crossingEdges="377 -377">
        <lane id=":247_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="699.31,1278.12 698.69,1265.34" outlineShape="697.31,1278.22 696.69,1265.43 696.68,1265.33 696.69,1265.43 698.24,1265.23 699.34,1264.78 700.00,1264.09 700.21,1263.17 700.68,1265.24 701.31,1278.02 701.31,1278.19"/>
    </edge>
    <edge id=":247_w0" function="walkingarea">
        <lane id=":247_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.10" width="4.00" shape="697.31,1278.22 697.41,1280.22 710.36,1284.24 712.32,1283.83 711.54,1281.93 710.08,1280.42 707.92,1279.29 705.07,1278.55 701.54,1278.19"/>
    </edge>
    <edge id=":247_w1" function="walkingarea">
        <lane id=":247_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="721.72,1281.88 723.68,1281.48 725.19,1280.08 725.76,1278.16 724.22,1277.85 723.03,1277.91 722.19,1278.34 721.69,1279.15 721.53,1280.33"/>
    </edge>
    <edge id=":247_w2" function="walkingarea">
        <lane id=":247_w2_0" index="0" allow="pedestrian" speed="2.78" length="16.51" width="4.00" shape="727.57,1272.03 728.13,1270.11 709.26,1254.67 707.54,1255.69 710.45,1260.51 712.91,1264.05 715.38,1266.66 718.33,1268.64 722.24,1270.32"/>
    </edge>
    <edge id=":247_w3" function="walkingarea">
        <lane id=":247_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="699.29,1260.60 697.57,1261.62 696.59,1263.44 696.69,1265.43 698.24,1265.23 699.34,1264.78 700.00,1264.09 700.21,1263.17 699.97,1262.00"/>
    </edge>
    <edge id=":249_0" function="internal">
        <lane id=":249_0_0" index="0" disallow="pedestrian" speed="6.19" length="10.85" shape="1217.85,648.35 1215.60,646.06 1213.48,645.41 1211.50,646.39 1209.65,649.01"/>
    </edge>
    <edge id=":249_1" function="internal">
        <lane id=":249_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.65" shape="1217.85,648.35 1214.29,643.36 1211.57,639.97 1208.18,637.49 1202.64,635.26"/>
    </edge>
    <edge id=":249_2" function="internal">
        <lane id=":249_2_0" index="0" disallow="pedestrian" speed="10.47" length="22.17" shape="1217.85,648.35 1214.35,642.51 1212.97,637.21 1213.70,632.46 1216.55,628.25"/>
    </edge>
    <edge id=":249_3" function="internal">
        <lane id=":249_3_0" index="0" disallow="pedestrian" speed="8.86" length="11.61" shape="1218.82,630.50 1217.74,632.73 1218.07,635.82 1219.82,639.75 1220.77,641.19"/>
    </edge>
    <edge id=":249_4" function="internal">
        <lane id=":249_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.99" shape="1218.82,630.50 1214.65,634.86 1211.98,638.21 1209.72,641.97 1206.81,647.54"/>
    </edge>
    <edge id=":249_5" function="internal">
        <lane id=":249_5_0" index="0" disallow="pedestrian" speed="10.98" length="5.11" shape="1218.82,630.50 1214.99,633.65 1214.85,633.71"/>
    </edge>
    <edge id=":249_13" function="internal">
        <lane id=":249_13_0" index="0" disallow="pedestrian" speed="8.86" length="4.01" shape="1220.77,641.19 1222.98,644.53"/>
    </edge>
    <edge id=":249_14" function="internal">
        <lane id=":249_14_0" index="0" disallow="pedestrian" speed="10.98" length="12.71" shape="1214.85,633.71 1211.01,635.49 1206.89,636.03 1202.64,635.26"/>
    </edge>
    <edge id=":249_6" function="internal">
        <lane id=":249_6_0" index="0" disallow="pedestrian" speed="9.87" length="14.27" shape="1203.63,632.22 1206.98,632.81 1210.25,632.34 1213.44,630.82 1216.55,628.25"/>
    </edge>
    <edge id=":249_7" function="internal">
        <lane id=":249_7_0" index="0" disallow="pedestrian" speed="13.89" length="23.05" shape="1203.63,632.22 1209.70,634.17 1214.30,636.09 1218.41,639.16 1222.98,644.53"/>
        <lane id=":249_7_1" index="1" disallow="pedestrian" speed="13.89" length="23.05" shape="1203.63,632.22 1209.34,634.52 1213.13,637.19 1216.36,640.93 1220.42,646.44"/>
    </edge>
    <edge id=":249_9" function="internal">
        <lane id=":249_9_0" index="0" disallow="pedestrian" speed="8.55" length="18.39" shape="1203.63,632.22 1207.40,634.35 1209.18,637.61 1208.98,642.01 1206.81,647.54"/>
    </edge>
    <edge id=":249_10" function="internal">
        <lane id=":249_10_0" index="0" disallow="pedestrian" speed="7.19" length="7.89" shape="1203.97,646.07 1205.61,642.07 1205.93,638.94 1205.77,638.56"/>
    </edge>
    <edge id=":249_11" function="internal">
        <lane id=":249_11_0" index="0" disallow="pedestrian" speed="13.89" length="21.95" shape="1203.97,646.07 1206.89,640.54 1209.34,636.49 1212.26,632.78 1216.55,628.25"/>
    </edge>
    <edge id=":249_12" function="internal">
        <lane id=":249_12_0" index="0" disallow="pedestrian" speed="8.48" length="4.67" shape="1203.97,646.07 1206.74,642.31"/>
    </edge>
    <edge id=":249_15" function="internal">
        <lane id=":249_15_0" index="0" disallow="pedestrian" speed="7.19" length="4.76" shape="1205.77,638.56 1204.94,636.67 1202.64,635.26"/>
    </edge>
    <edge id=":249_16" function="internal">
        <lane id=":249_16_0" index="0" disallow="pedestrian" speed="8.48" length="16.95" shape="1206.74,642.31 1207.49,641.29 1211.40,639.76 1215.71,641.47 1220.42,646.44"/>
    </edge>
    <edge id=":249_c0" function="crossing" crossingEdges="390 -390">
        <lane id=":249_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1223.07,641.97 1215.37,647.70" outlineShape="1224.27,643.57 1216.57,649.30 1215.55,648.16 1214.58,647.50 1213.64,647.33 1212.74,647.65 1214.18,646.10 1221.88,640.36 1222.00,640.27 1222.22,640.66"/>
    </edge>
    <edge id=":249_c1" function="crossing" crossingEdges="382 -382">
        <lane id=":249_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1214.00,628.54 1218.55,633.05" outlineShape="1215.41,627.12 1219.96,631.63 1219.35,632.69 1219.27,634.13 1219.64,635.60 1217.14,634.47 1212.60,629.96 1212.25,629.62 1213.59,628.75"/>
    </edge>
    <edge id=":249_c2" function="crossing" crossingEdges="-250 250">
        <lane id=":249_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1204.04,637.41 1206.03,631.33" outlineShape="1202.14,636.79 1204.13,630.70 1204.16,630.61 1206.07,631.13 1207.98,631.15 1208.21,631.11 1207.93,631.95 1205.94,638.03 1204.29,639.83 1204.31,639.60 1204.02,638.34 1203.30,637.40"/>
    </edge>
    <edge id=":249_c3" function="crossing" crossingEdges="378 -378">
        <lane id=":249_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1211.99,647.97 1203.47,643.56" outlineShape="1211.07,649.75 1202.55,645.33 1202.46,645.29 1203.57,643.10 1204.03,641.60 1204.39,641.78 1212.91,646.20 1214.58,647.50 1213.64,647.33 1212.74,647.65 1211.89,648.46"/>
    </edge>
    <edge id=":249_w0" function="walkingarea">
        <lane id=":249_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="1211.07,649.75 1212.85,650.67 1214.96,650.50 1216.57,649.30 1215.55,648.16 1214.58,647.50 1213.64,647.33 1212.74,647.65 1211.89,648.46"/>
    </edge>
    <edge id=":249_w1" function="walkingarea">
        <lane id=":249_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.97" width="4.00" shape="1224.27,643.57 1225.87,642.38 1221.38,633.03 1219.96,631.63 1219.35,632.69 1219.27,634.13 1219.73,635.93 1220.71,638.11 1222.22,640.66"/>
    </edge>
    <edge id=":249_w2" function="walkingarea">
        <lane id=":249_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.22" width="4.00" shape="1215.41,627.12 1213.99,625.71 1204.75,628.80 1204.13,630.70 1206.07,631.13 1207.98,631.15 1209.87,630.76 1211.74,629.96 1213.59,628.75"/>
    </edge>
    <edge id=":249_w3" function="walkingarea">
        <lane id=":249_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.28" width="4.00" shape="1202.14,636.79 1201.52,638.69 1200.77,644.41 1202.55,645.33 1203.57,643.10 1204.16,641.19 1204.31,639.60 1204.02,638.34 1203.30,637.40"/>
    </edge>
    <edge id=":257_0" function="internal">
        <lane id=":257_0_0" index="0" disallow="pedestrian" speed="8.35" length="9.82" shape="1061.84,420.08 1057.10,420.92 1053.71,422.41 1052.81,423.35"/>
    </edge>
    <edge id=":257_1" function="internal">
        <lane id=":257_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.04" shape="1061.84,420.08 1038.80,421.79"/>
        <lane id=":257_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.04" shape="1061.54,416.89 1038.63,418.60"/>
    </edge>
    <edge id=":257_3" function="internal">
        <lane id=":257_3_0" index="0" disallow="pedestrian" speed="8.50" length="6.14" shape="1061.54,416.89 1055.52,416.76 1055.41,416.71"/>
    </edge>
    <edge id=":257_14" function="internal">
        <lane id=":257_14_0" index="0" disallow="pedestrian" speed="8.35" length="4.53" shape="1052.81,423.35 1051.66,424.55 1050.97,427.34"/>
    </edge>
    <edge id=":257_15" function="internal">
        <lane id=":257_15_0" index="0" disallow="pedestrian" speed="8.50" length="13.12" shape="1055.41,416.71 1051.49,415.02 1049.43,411.69 1049.35,406.76"/>
    </edge>
    <edge id=":257_4" function="internal">
        <lane id=":257_4_0" index="0" disallow="pedestrian" speed="6.28" length="5.66" shape="1055.67,407.77 1055.63,410.60 1056.54,412.54 1057.15,412.87"/>
    </edge>
    <edge id=":257_5" function="internal">
        <lane id=":257_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.24" shape="1055.67,407.77 1054.28,413.61 1052.75,417.53 1051.51,421.46 1050.97,427.34"/>
    </edge>
    <edge id=":257_6" function="internal">
        <lane id=":257_6_0" index="0" disallow="pedestrian" speed="10.13" length="4.53" shape="1052.51,407.26 1051.14,411.58"/>
    </edge>
    <edge id=":257_16" function="internal">
        <lane id=":257_16_0" index="0" disallow="pedestrian" speed="6.28" length="4.28" shape="1057.15,412.87 1058.41,413.57 1061.24,413.71"/>
    </edge>
    <edge id=":257_17" function="internal">
        <lane id=":257_17_0" index="0" disallow="pedestrian" speed="10.13" length="15.08" shape="1051.14,411.58 1051.01,411.98 1048.19,415.45 1044.06,417.65 1038.63,418.60"/>
    </edge>
    <edge id=":257_7" function="internal">
        <lane id=":257_7_0" index="0" disallow="pedestrian" speed="8.35" length="9.04" shape="1038.46,415.40 1041.32,414.71 1043.56,412.95 1045.18,410.13"/>
    </edge>
    <edge id=":257_8" function="internal">
        <lane id=":257_8_0" index="0" disallow="pedestrian" speed="13.89" length="22.84" shape="1038.46,415.40 1061.24,413.71"/>
    </edge>
    <edge id=":257_9" function="internal">
        <lane id=":257_9_0" index="0" disallow="pedestrian" speed="9.21" length="4.34" shape="1038.46,415.40 1042.78,415.79"/>
    </edge>
    <edge id=":257_18" function="internal">
        <lane id=":257_18_0" index="0" disallow="pedestrian" speed="8.35" length="4.01" shape="1045.18,410.13 1046.19,406.25"/>
    </edge>
    <edge id=":257_19" function="internal">
        <lane id=":257_19_0" index="0" disallow="pedestrian" speed="9.21" length="15.65" shape="1042.78,415.79 1043.96,415.90 1047.88,418.06 1050.22,421.87 1050.97,427.34"/>
    </edge>
    <edge id=":257_10" function="internal">
        <lane id=":257_10_0" index="0" disallow="pedestrian" speed="6.44" length="4.94" shape="1044.57,427.30 1044.22,424.78 1043.14,423.02 1042.86,422.86"/>
    </edge>
    <edge id=":257_11" function="internal">
        <lane id=":257_11_0" index="0" disallow="pedestrian" speed="13.89" length="20.90" shape="1044.57,427.30 1044.62,421.03 1044.78,416.73 1045.25,412.46 1046.19,406.25"/>
        <lane id=":257_11_1" index="1" disallow="pedestrian" speed="13.89" length="20.90" shape="1047.77,427.32 1047.81,421.19 1047.97,416.99 1048.43,412.82 1049.35,406.76"/>
    </edge>
    <edge id=":257_13" function="internal">
        <lane id=":257_13_0" index="0" disallow="pedestrian" speed="10.08" length="6.12" shape="1047.77,427.32 1048.64,421.84 1048.94,421.36"/>
    </edge>
    <edge id=":257_20" function="internal">
        <lane id=":257_20_0" index="0" disallow="pedestrian" speed="6.44" length="4.29" shape="1042.86,422.86 1041.34,422.02 1038.80,421.79"/>
    </edge>
    <edge id=":257_21" function="internal">
        <lane id=":257_21_0" index="0" disallow="pedestrian" speed="10.08" length="15.26" shape="1048.94,421.36 1051.17,417.74 1055.37,415.03 1061.24,413.71"/>
    </edge>
    <edge id=":257_c0" function="crossing" crossingEdges="392 -392">
        <lane id=":257_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1059.10,412.30 1060.00,421.86" outlineShape="1061.09,412.12 1061.99,421.67 1059.12,422.08 1058.04,422.36 1058.01,422.05 1057.11,412.49 1057.35,410.42 1057.85,411.31 1058.64,411.85 1059.72,412.12"/>
    </edge>
    <edge id=":257_c1" function="crossing" crossingEdges="416 -416">
        <lane id=":257_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1044.30,407.98 1056.94,410.00" outlineShape="1044.61,406.00 1057.25,408.02 1057.16,409.39 1057.36,410.49 1057.85,411.31 1058.64,411.85 1056.62,411.97 1043.98,409.95 1043.52,409.88 1044.11,408.31"/>
    </edge>
    <edge id=":257_c2" function="crossing" crossingEdges="-337 337">
        <lane id=":257_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1040.88,423.29 1040.38,413.70" outlineShape="1038.88,423.39 1038.38,413.80 1039.95,413.51 1041.31,412.82 1042.28,411.88 1042.37,413.60 1042.88,423.18 1042.62,425.30 1042.53,425.03 1041.96,424.26 1041.16,423.73 1040.14,423.44"/>
    </edge>
    <edge id=":257_c3" function="crossing" crossingEdges="-258 258">
        <lane id=":257_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1052.58,425.35 1042.98,425.29" outlineShape="1052.57,427.35 1042.97,427.29 1042.86,426.04 1042.53,425.03 1041.96,424.26 1041.16,423.73 1040.89,423.65 1042.99,423.29 1052.59,423.35 1054.82,423.63 1053.63,424.59 1052.84,425.86"/>
    </edge>
    <edge id=":257_w0" function="walkingarea">
        <lane id=":257_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.79" width="4.00" shape="1052.57,427.35 1054.57,427.36 1062.18,423.66 1061.99,421.67 1059.12,422.08 1056.77,422.70 1054.94,423.53 1053.63,424.59 1052.84,425.86"/>
    </edge>
    <edge id=":257_w1" function="walkingarea">
        <lane id=":257_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="1061.09,412.12 1060.91,410.12 1059.23,408.34 1057.25,408.02 1057.16,409.39 1057.36,410.49 1057.85,411.31 1058.64,411.85 1059.72,412.12"/>
    </edge>
    <edge id=":257_w2" function="walkingarea">
        <lane id=":257_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.06" width="4.00" shape="1044.61,406.00 1042.64,405.69 1038.27,411.81 1038.38,413.80 1039.95,413.51 1041.31,412.82 1042.45,411.72 1043.39,410.22 1044.11,408.31"/>
    </edge>
    <edge id=":257_w3" function="walkingarea">
        <lane id=":257_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="1038.88,423.39 1038.99,425.39 1040.97,427.28 1042.97,427.29 1042.86,426.04 1042.53,425.03 1041.96,424.26 1041.16,423.73 1040.14,423.44"/>
    </edge>
    <edge id=":261_0" function="internal">
        <lane id=":261_0_0" index="0" disallow="pedestrian" speed="6.18" length="6.84" shape="1147.30,951.00 1144.78,948.88 1142.59,948.44 1141.50,949.18"/>
    </edge>
    <edge id=":261_1" function="internal">
        <lane id=":261_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.81" shape="1147.30,951.00 1142.43,945.59 1139.41,941.53 1137.35,936.96 1135.35,930.00"/>
        <lane id=":261_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.81" shape="1149.67,948.84 1145.10,943.79 1142.26,939.99 1140.32,935.71 1138.45,929.20"/>
    </edge>
    <edge id=":261_9" function="internal">
        <lane id=":261_9_0" index="0" disallow="pedestrian" speed="6.18" length="4.21" shape="1141.50,949.18 1140.75,949.69 1139.23,952.61"/>
    </edge>
    <edge id=":261_3" function="internal">
        <lane id=":261_3_0" index="0" disallow="pedestrian" speed="13.89" length="21.26" shape="1141.55,928.40 1143.63,933.94 1146.31,937.24 1149.82,940.16 1154.40,944.54"/>
        <lane id=":261_3_1" index="1" disallow="pedestrian" speed="13.89" length="21.26" shape="1141.55,928.40 1143.24,934.25 1145.07,938.25 1147.76,941.90 1152.04,946.69"/>
    </edge>
    <edge id=":261_5" function="internal">
        <lane id=":261_5_0" index="0" disallow="pedestrian" speed="13.89" length="6.65" shape="1141.55,928.40 1142.71,934.95"/>
    </edge>
    <edge id=":261_10" function="internal">
        <lane id=":261_10_0" index="0" disallow="pedestrian" speed="13.89" length="18.15" shape="1142.71,934.95 1142.59,940.61 1141.36,946.22 1139.23,952.61"/>
    </edge>
    <edge id=":261_6" function="internal">
        <lane id=":261_6_0" index="0" disallow="pedestrian" speed="13.89" length="22.09" shape="1133.21,950.46 1135.36,944.58 1136.54,940.33 1136.59,936.04 1135.35,930.00"/>
        <lane id=":261_6_1" index="1" disallow="pedestrian" speed="13.89" length="22.09" shape="1136.22,951.54 1138.55,945.12 1139.80,940.48 1139.81,935.79 1138.45,929.20"/>
    </edge>
    <edge id=":261_8" function="internal">
        <lane id=":261_8_0" index="0" disallow="pedestrian" speed="8.49" length="18.07" shape="1136.22,951.54 1139.35,945.25 1143.02,942.34 1147.25,942.82 1148.89,944.15"/>
    </edge>
    <edge id=":261_11" function="internal">
        <lane id=":261_11_0" index="0" disallow="pedestrian" speed="8.49" length="4.05" shape="1148.89,944.15 1152.04,946.69"/>
    </edge>
    <edge id=":261_c0" function="crossing" crossingEdges="418 -418">
        <lane id=":261_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1154.24,941.98 1144.77,950.59" outlineShape="1155.59,943.46 1146.12,952.07 1144.97,951.01 1143.93,950.44 1142.98,950.37 1142.13,950.80 1143.43,949.12 1152.89,940.50 1152.73,940.65"/>
    </edge>
    <edge id=":261_c1" function="crossing" crossingEdges="-262 262">
        <lane id=":261_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1134.30,932.34 1143.60,929.94" outlineShape="1133.70,930.42 1143.19,927.98 1144.36,931.81 1134.68,934.30"/>
    </edge>
    <edge id=":261_c2" function="crossing" crossingEdges="424 -424">
        <lane id=":261_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1141.41,951.27 1132.37,948.04" outlineShape="1140.74,953.15 1131.70,949.92 1133.08,946.17 1142.08,949.38 1143.93,950.44 1142.98,950.37 1142.13,950.80 1141.39,951.73"/>
    </edge>
    <edge id=":261_w0" function="walkingarea">
        <lane id=":261_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="1140.74,953.15 1142.62,953.82 1144.64,953.42 1146.12,952.07 1144.97,951.01 1143.93,950.44 1142.98,950.37 1142.13,950.80 1141.39,951.73"/>
    </edge>
    <edge id=":261_w1" function="walkingarea">
        <lane id=":261_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.59" width="4.00" shape="1155.59,943.46 1157.07,942.11 1145.03,927.50 1143.10,928.00 1144.42,931.98 1145.95,934.65 1147.76,936.58 1149.93,938.32 1152.51,940.43"/>
    </edge>
    <edge id=":261_w2" function="walkingarea">
        <lane id=":261_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.39" width="4.00" shape="1133.80,930.40 1131.86,930.90 1129.81,949.25 1131.70,949.92 1133.17,945.93 1134.26,942.86 1134.91,940.26 1135.08,937.63 1134.73,934.50"/>
    </edge>
    <edge id=":266_0" function="internal">
        <lane id=":266_0_0" index="0" disallow="pedestrian" speed="6.22" length="6.16" shape="631.84,170.15 631.22,167.19 629.84,165.50 628.90,165.32"/>
    </edge>
    <edge id=":266_1" function="internal">
        <lane id=":266_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.42" shape="631.84,170.15 630.84,163.91 628.83,159.10 625.84,154.11 621.91,147.31"/>
        <lane id=":266_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.42" shape="631.84,170.15 631.29,163.71 630.28,158.43 628.27,152.92 624.74,145.80"/>
    </edge>
    <edge id=":266_3" function="internal">
        <lane id=":266_3_0" index="0" disallow="pedestrian" speed="13.89" length="7.95" shape="631.84,170.15 631.56,163.66 631.71,162.21"/>
    </edge>
    <edge id=":266_16" function="internal">
        <lane id=":266_16_0" index="0" disallow="pedestrian" speed="6.22" length="4.25" shape="628.90,165.32 627.70,165.09 624.79,165.94"/>
    </edge>
    <edge id=":266_17" function="internal">
        <lane id=":266_17_0" index="0" disallow="pedestrian" speed="13.89" length="17.01" shape="631.71,162.21 632.11,158.38 634.15,153.17 638.32,146.86"/>
    </edge>
    <edge id=":266_4" function="internal">
        <lane id=":266_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.46" shape="643.43,150.70 640.03,155.62 638.36,159.48 637.93,163.71 638.03,165.73"/>
    </edge>
    <edge id=":266_5" function="internal">
        <lane id=":266_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.73" shape="643.43,150.70 639.01,156.44 635.51,160.06 631.31,162.82 624.79,165.94"/>
        <lane id=":266_5_1" index="1" disallow="pedestrian" speed="13.89" length="23.73" shape="640.87,148.78 636.74,154.14 633.47,157.53 629.56,160.11 623.47,163.03"/>
    </edge>
    <edge id=":266_7" function="internal">
        <lane id=":266_7_0" index="0" disallow="pedestrian" speed="8.48" length="5.01" shape="640.87,148.78 637.27,152.26"/>
    </edge>
    <edge id=":266_18" function="internal">
        <lane id=":266_18_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="638.03,165.73 638.23,169.73"/>
    </edge>
    <edge id=":266_19" function="internal">
        <lane id=":266_19_0" index="0" disallow="pedestrian" speed="8.48" length="16.39" shape="637.27,152.26 636.67,152.84 632.58,153.69 628.60,151.35 624.74,145.80"/>
    </edge>
    <edge id=":266_8" function="internal">
        <lane id=":266_8_0" index="0" disallow="pedestrian" speed="6.19" length="6.53" shape="627.56,144.30 629.42,146.87 631.41,147.83 632.51,147.49"/>
    </edge>
    <edge id=":266_9" function="internal">
        <lane id=":266_9_0" index="0" disallow="pedestrian" speed="13.89" length="27.49" shape="627.56,144.30 631.09,150.06 634.32,155.16 636.84,161.19 638.23,169.73"/>
        <lane id=":266_9_1" index="1" disallow="pedestrian" speed="13.89" length="27.49" shape="627.56,144.30 630.59,150.15 632.73,155.43 634.16,161.55 635.04,169.94"/>
    </edge>
    <edge id=":266_11" function="internal">
        <lane id=":266_11_0" index="0" disallow="pedestrian" speed="9.64" length="6.89" shape="627.56,144.30 630.02,150.56 630.03,150.72"/>
    </edge>
    <edge id=":266_20" function="internal">
        <lane id=":266_20_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="632.51,147.49 633.52,147.19 635.76,144.93"/>
    </edge>
    <edge id=":266_21" function="internal">
        <lane id=":266_21_0" index="0" disallow="pedestrian" speed="9.64" length="15.22" shape="630.03,150.72 630.16,155.77 627.97,159.93 623.47,163.03"/>
    </edge>
    <edge id=":266_12" function="internal">
        <lane id=":266_12_0" index="0" disallow="pedestrian" speed="7.86" length="10.30" shape="622.14,160.12 624.12,158.41 624.74,155.71 624.01,152.01 623.54,150.97"/>
    </edge>
    <edge id=":266_13" function="internal">
        <lane id=":266_13_0" index="0" disallow="pedestrian" speed="13.89" length="21.07" shape="622.14,160.12 627.25,157.15 630.07,154.03 632.32,150.16 635.76,144.93"/>
        <lane id=":266_13_1" index="1" disallow="pedestrian" speed="13.89" length="21.07" shape="622.14,160.12 627.63,157.48 631.29,155.07 634.42,151.87 638.32,146.86"/>
    </edge>
    <edge id=":266_15" function="internal">
        <lane id=":266_15_0" index="0" disallow="pedestrian" speed="8.48" length="3.87" shape="622.14,160.12 625.88,159.12"/>
    </edge>
    <edge id=":266_22" function="internal">
        <lane id=":266_22_0" index="0" disallow="pedestrian" speed="7.86" length="4.01" shape="623.54,150.97 621.91,147.31"/>
    </edge>
    <edge id=":266_23" function="internal">
        <lane id=":266_23_0" index="0" disallow="pedestrian" speed="8.48" length="16.61" shape="625.88,159.12 627.41,158.71 631.31,159.87 633.85,163.62 635.04,169.94"/>
    </edge>
    <edge id=":266_c0" function="crossing" crossingEdges="-267 267">
        <lane id=":266_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="639.69,167.63 630.11,168.26" outlineShape="639.92,169.61 630.25,170.25 630.02,168.82 629.57,167.76 628.89,167.10 627.97,166.82 629.98,166.26 639.56,165.63"/>
    </edge>
    <edge id=":266_c1" function="crossing" crossingEdges="447 -447">
        <lane id=":266_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="633.28,145.57 643.51,153.26" outlineShape="634.48,143.97 644.71,151.66 642.38,154.91 632.07,147.17 630.66,145.61 631.56,145.92 632.49,145.75 633.47,145.10"/>
    </edge>
    <edge id=":266_c2" function="crossing" crossingEdges="429 -429">
        <lane id=":266_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="621.44,149.82 629.91,145.31" outlineShape="620.50,148.06 628.97,143.54 629.80,144.81 630.66,145.61 631.56,145.92 632.49,145.75 630.85,147.07 622.38,151.59 622.17,151.70 621.85,150.82"/>
    </edge>
    <edge id=":266_c3" function="crossing" crossingEdges="431 -431">
        <lane id=":266_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="627.27,166.57 623.30,157.83" outlineShape="625.49,167.49 621.44,158.57 622.50,157.89 623.04,156.72 623.12,155.16 625.12,157.01 629.09,165.75 629.57,167.76 628.89,167.10 627.97,166.82 626.83,166.92"/>
    </edge>
    <edge id=":266_w0" function="walkingarea">
        <lane id=":266_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="625.45,167.40 626.28,169.22 628.25,170.38 630.25,170.25 630.02,168.82 629.57,167.76 628.89,167.10 627.97,166.82 626.83,166.92"/>
    </edge>
    <edge id=":266_w1" function="walkingarea">
        <lane id=":266_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.70" width="4.00" shape="639.82,169.62 641.82,169.49 646.31,152.87 644.71,151.66 642.36,154.93 640.82,157.56 639.94,159.95 639.58,162.49 639.59,165.58"/>
    </edge>
    <edge id=":266_w2" function="walkingarea">
        <lane id=":266_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="634.48,143.97 632.88,142.77 630.74,142.60 628.97,143.54 629.80,144.81 630.66,145.61 631.56,145.92 632.49,145.75 633.47,145.10"/>
    </edge>
    <edge id=":266_w3" function="walkingarea">
        <lane id=":266_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.66" width="4.00" shape="620.50,148.06 618.74,149.00 620.65,156.84 621.48,158.66 622.50,157.89 623.04,156.72 623.12,155.16 622.72,153.19 621.85,150.82"/>
    </edge>
    <edge id=":275_w0" function="walkingarea">
        <lane id=":275_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="411.16,219.98 413.05,219.32 400.21,223.82 402.10,223.16"/>
    </edge>
    <edge id=":277_0" function="internal">
        <lane id=":277_0_0" index="0" disallow="pedestrian" speed="6.19" length="6.53" shape="118.72,499.83 116.11,498.04 113.91,497.79 112.99,498.48"/>
    </edge>
    <edge id=":277_1" function="internal">
        <lane id=":277_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.59" shape="118.72,499.83 114.15,495.95 110.49,493.87 106.35,492.94 100.33,492.48"/>
        <lane id=":277_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.59" shape="120.88,497.47 115.82,493.16 111.77,490.85 107.18,489.80 100.52,489.29"/>
    </edge>
    <edge id=":277_8" function="internal">
        <lane id=":277_8_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="112.99,498.48 112.14,499.11 110.79,501.98"/>
    </edge>
    <edge id=":277_3" function="internal">
        <lane id=":277_3_0" index="0" disallow="pedestrian" speed="13.89" length="24.68" shape="100.71,486.09 107.37,486.80 112.84,488.29 117.83,490.94 123.04,495.10"/>
    </edge>
    <edge id=":277_4" function="internal">
        <lane id=":277_4_0" index="0" disallow="pedestrian" speed="9.25" length="5.30" shape="100.71,486.09 105.89,487.20"/>
    </edge>
    <edge id=":277_9" function="internal">
        <lane id=":277_9_0" index="0" disallow="pedestrian" speed="9.25" length="17.61" shape="105.89,487.20 106.88,487.41 110.62,490.50 111.92,495.36 110.79,501.98"/>
    </edge>
    <edge id=":277_5" function="internal">
        <lane id=":277_5_0" index="0" disallow="pedestrian" speed="6.48" length="6.25" shape="104.68,500.07 105.25,496.89 104.72,494.57 104.24,494.15"/>
        <lane id=":277_5_1" index="1" disallow="pedestrian" speed="7.98" length="12.71" shape="107.73,501.02 108.59,496.13 107.67,492.54 104.98,490.26 104.48,490.15"/>
    </edge>
    <edge id=":277_7" function="internal">
        <lane id=":277_7_0" index="0" disallow="pedestrian" speed="8.48" length="17.34" shape="107.73,501.02 110.50,494.86 113.98,491.82 118.16,491.90 119.65,492.88"/>
    </edge>
    <edge id=":277_10" function="internal">
        <lane id=":277_10_0" index="0" disallow="pedestrian" speed="6.48" length="4.38" shape="104.24,494.15 103.08,493.10 100.33,492.48"/>
        <lane id=":277_10_1" index="1" disallow="pedestrian" speed="7.98" length="4.05" shape="104.48,490.15 100.52,489.29"/>
    </edge>
    <edge id=":277_11" function="internal">
        <lane id=":277_11_0" index="0" disallow="pedestrian" speed="8.48" length="4.05" shape="119.65,492.88 123.04,495.10"/>
    </edge>
    <edge id=":277_c0" function="crossing" crossingEdges="-278 278">
        <lane id=":277_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="122.64,492.57 116.17,499.67" outlineShape="124.11,493.92 117.65,501.02 117.58,501.09 117.65,501.02 116.44,500.10 115.37,499.64 114.41,499.65 113.59,500.12 114.69,498.32 121.16,491.23"/>
    </edge>
    <edge id=":277_c1" function="crossing" crossingEdges="452 -452">
        <lane id=":277_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="102.24,494.20 102.80,484.61" outlineShape="100.24,494.08 100.80,484.50 104.90,482.90 100.92,482.50 100.81,484.40 104.80,484.73 104.23,494.32 103.51,496.49 103.24,495.59 102.59,494.81 101.59,494.31"/>
    </edge>
    <edge id=":277_c2" function="crossing" crossingEdges="450 -450">
        <lane id=":277_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="112.91,500.55 103.75,497.68" outlineShape="112.31,502.46 103.15,499.59 103.53,497.98 103.56,496.65 103.24,495.59 103.06,495.37 104.35,495.77 113.51,498.64 115.37,499.64 114.41,499.65 113.59,500.12 112.89,501.06"/>
    </edge>
    <edge id=":277_w0" function="walkingarea">
        <lane id=":277_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="112.31,502.46 114.22,503.06 116.30,502.49 117.65,501.02 116.44,500.10 115.37,499.64 114.41,499.65 113.59,500.12 112.89,501.06"/>
    </edge>
    <edge id=":277_w1" function="walkingarea">
        <lane id=":277_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.47" width="4.00" shape="124.11,493.92 125.46,492.44 121.77,489.41 118.03,487.00 114.16,485.17 110.08,483.84 105.69,482.97 100.92,482.50 100.80,484.50 106.24,484.86 110.36,485.39 113.68,486.31 116.73,487.88 120.03,490.33"/>
    </edge>
    <edge id=":277_w2" function="walkingarea">
        <lane id=":277_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.74" width="4.00" shape="100.24,494.08 100.12,496.08 101.24,498.99 103.15,499.59 103.53,497.98 103.56,496.65 103.24,495.59 102.59,494.81 101.59,494.31"/>
    </edge>
    <edge id=":283_0" function="internal">
        <lane id=":283_0_0" index="0" disallow="pedestrian" speed="8.54" length="23.72" shape="82.09,623.98 74.58,625.31 69.94,623.95 68.17,619.89 69.27,613.14"/>
        <lane id=":283_0_1" index="1" disallow="pedestrian" speed="7.83" length="19.69" shape="82.09,623.98 76.16,624.95 72.55,623.63 71.28,620.01 72.33,614.10"/>
    </edge>
    <edge id=":283_2" function="internal">
        <lane id=":283_2_0" index="0" disallow="pedestrian" speed="6.18" length="7.53" shape="75.38,615.06 74.76,618.56 75.52,620.71 77.10,621.29"/>
    </edge>
    <edge id=":283_3" function="internal">
        <lane id=":283_3_0" index="0" disallow="pedestrian" speed="6.18" length="4.15" shape="77.10,621.29 77.65,621.49 81.17,620.91"/>
    </edge>
    <edge id=":283_c0" function="crossing" crossingEdges="-284 284">
        <lane id=":283_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="78.79,619.96 80.63,626.09" outlineShape="80.71,619.38 82.54,625.51 78.97,627.52 79.11,627.57 83.12,627.43 82.57,625.61 78.71,626.66 76.88,620.53 76.59,618.46 77.00,619.25 77.83,619.69 79.07,619.73"/>
    </edge>
    <edge id=":283_w0" function="walkingarea">
        <lane id=":283_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.36" width="4.00" shape="67.75,612.66 65.84,612.07 65.81,615.91 67.65,619.81 70.85,623.33 74.84,626.06 79.11,627.57 83.12,627.43 82.54,625.51 79.14,625.64 75.49,624.40 72.07,622.13 69.32,619.18 67.73,615.91"/>
    </edge>
    <edge id=":283_w1" function="walkingarea">
        <lane id=":283_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="80.71,619.38 80.13,617.47 78.82,616.13 76.91,615.53 76.53,617.17 76.56,618.41 77.00,619.25 77.83,619.69 79.07,619.73"/>
    </edge>
    <edge id=":291_0" function="internal">
        <lane id=":291_0_0" index="0" disallow="pedestrian" speed="11.72" length="8.19" shape="200.63,786.20 200.82,788.92 201.38,790.92 201.47,792.73 200.26,794.85"/>
        <lane id=":291_0_1" index="1" disallow="pedestrian" speed="10.58" length="8.19" shape="200.63,786.20 200.40,788.34 200.01,789.80 199.23,791.09 197.85,792.74"/>
    </edge>
    <edge id=":291_2" function="internal">
        <lane id=":291_2_0" index="0" disallow="pedestrian" speed="9.03" length="5.26" shape="195.45,790.63 196.44,789.44 197.00,788.52 197.28,787.47 197.44,785.93"/>
    </edge>
    <edge id=":291_c0" function="crossing" crossingEdges="-292 292">
        <lane id=":291_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="195.68,787.79 202.06,788.33" outlineShape="195.85,785.80 202.23,786.34 202.25,788.46 202.55,790.14 202.61,790.38 201.89,790.32 195.52,789.79 193.86,789.24 194.25,789.57 194.82,788.90 195.22,788.37 195.49,787.88 195.66,787.34 195.77,786.68"/>
    </edge>
    <edge id=":291_w0" function="walkingarea">
        <lane id=":291_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.89" width="4.00" shape="201.46,795.91 202.97,797.22 204.26,795.40 204.77,793.84 204.76,792.36 204.49,790.77 204.22,788.88 204.22,786.50 202.23,786.34 202.25,788.46 202.55,790.14 202.88,791.56 202.98,792.88 202.59,794.28"/>
    </edge>
    <edge id=":291_w1" function="walkingarea">
        <lane id=":291_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.72" width="4.00" shape="195.85,785.80 193.86,785.63 192.74,788.26 194.25,789.57 194.82,788.90 195.22,788.37 195.49,787.88 195.66,787.34 195.77,786.68"/>
    </edge>
    <edge id=":331_w0" function="walkingarea">
        <lane id=":331_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="298.84,677.29 297.36,678.64 305.04,671.62 303.56,672.97"/>
    </edge>
    <edge id=":333_w0" function="walkingarea">
        <lane id=":333_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="291.33,73.73 293.25,73.17 280.20,77.01 282.12,76.44"/>
    </edge>
    <edge id=":335_w0" function="walkingarea">
        <lane id=":335_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="201.74,185.39 202.54,183.56 195.82,198.96 196.62,197.13"/>
    </edge>
    <edge id=":339_w0" function="walkingarea">
        <lane id=":339_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="917.48,1106.55 915.76,1107.57 930.22,1099.01 928.50,1100.03"/>
    </edge>
    <edge id=":341_w0" function="walkingarea">
        <lane id=":341_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="235.73,1181.61 234.15,1180.38 247.39,1190.72 245.81,1189.49"/>
    </edge>
    <edge id=":343_w0" function="walkingarea">
        <lane id=":343_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="513.97,1145.37 513.59,1147.34 516.18,1133.98 515.80,1135.95"/>
    </edge>
    <edge id=":348_w0" function="walkingarea">
        <lane id=":348_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="751.94,1474.86 749.98,1475.27 763.30,1472.50 761.34,1472.91"/>
    </edge>
    <edge id=":352_w0" function="walkingarea">
        <lane id=":352_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="871.25,1321.05 870.68,1322.97 873.62,1312.99 873.05,1314.91"/>
    </edge>
    <edge id=":376_w0" function="walkingarea">
        <lane id=":376_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="499.47,1275.03 499.37,1273.03 500.19,1289.81 500.09,1287.81"/>
    </edge>
    <edge id=":381_w0" function="walkingarea">
        <lane id=":381_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1341.32,509.17 1342.74,510.58 1335.36,503.26 1336.78,504.67"/>
    </edge>
    <edge id=":389_0" function="internal">
        <lane id=":389_0_0" index="0" disallow="pedestrian" speed="9.45" length="28.25" shape="1326.65,783.75 1330.33,790.97 1330.36,797.35 1326.73,802.17 1319.42,804.67"/>
        <lane id=":389_0_1" index="1" disallow="pedestrian" speed="8.50" length="22.56" shape="1324.08,785.66 1327.67,791.89 1328.02,796.60 1325.14,799.80 1319.03,801.49"/>
    </edge>
    <edge id=":389_2" function="internal">
        <lane id=":389_2_0" index="0" disallow="pedestrian" speed="6.17" length="7.02" shape="1318.27,795.14 1321.53,794.30 1323.15,792.75 1323.15,791.34"/>
    </edge>
    <edge id=":389_3" function="internal">
        <lane id=":389_3_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="1323.15,791.34 1323.15,790.51 1321.51,787.57"/>
    </edge>
    <edge id=":389_c0" function="crossing" crossingEdges="-390 390">
        <lane id=":389_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1321.43,790.13 1329.12,784.40" outlineShape="1320.23,788.53 1327.93,782.79 1331.06,785.45 1329.53,781.60 1327.93,782.79 1330.32,786.00 1322.62,791.73 1320.73,792.69 1321.32,791.97 1321.44,791.03 1321.07,789.88"/>
    </edge>
    <edge id=":389_w0" function="walkingarea">
        <lane id=":389_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.86" width="4.00" shape="1319.61,806.26 1319.85,808.24 1324.00,806.39 1327.46,802.45 1329.99,797.20 1331.34,791.44 1331.27,785.97 1329.53,781.60 1327.93,782.79 1329.61,786.77 1329.81,791.61 1328.72,796.65 1326.53,801.21 1323.43,804.64"/>
    </edge>
    <edge id=":389_w1" function="walkingarea">
        <lane id=":389_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="1320.23,788.53 1318.63,789.72 1317.84,791.56 1318.08,793.55 1319.64,793.23 1320.72,792.70 1321.32,791.97 1321.44,791.03 1321.07,789.88"/>
    </edge>
    <edge id=":391_w0" function="walkingarea">
        <lane id=":391_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="1266.70,402.36 1266.89,404.35 1265.61,390.81 1265.80,392.80"/>
    </edge>
    <edge id=":40_0" function="internal">
        <lane id=":40_0_0" index="0" disallow="pedestrian" speed="13.89" length="27.94" shape="516.22,648.33 510.37,641.68 506.32,636.42 502.62,631.87 497.81,627.37"/>
    </edge>
    <edge id=":40_1" function="internal">
        <lane id=":40_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.55" shape="518.53,646.11 514.69,640.87 512.44,634.82 511.78,627.96 512.22,624.29"/>
    </edge>
    <edge id=":40_2" function="internal">
        <lane id=":40_2_0" index="0" disallow="pedestrian" speed="9.31" length="18.97" shape="518.53,646.11 514.98,641.00 514.39,636.18 516.78,631.67 518.96,629.95"/>
    </edge>
    <edge id=":40_13" function="internal">
        <lane id=":40_13_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" shape="512.22,624.29 512.71,620.30"/>
    </edge>
    <edge id=":40_14" function="internal">
        <lane id=":40_14_0" index="0" disallow="pedestrian" speed="9.31" length="4.03" shape="518.96,629.95 522.13,627.45"/>
    </edge>
    <edge id=":40_3" function="internal">
        <lane id=":40_3_0" index="0" disallow="pedestrian" speed="6.58" length="6.45" shape="525.40,632.95 522.73,635.01 521.46,637.15 521.50,637.74"/>
    </edge>
    <edge id=":40_4" function="internal">
        <lane id=":40_4_0" index="0" disallow="pedestrian" speed="13.34" length="26.00" shape="525.40,632.95 519.22,635.25 512.56,635.09 505.43,632.46 501.15,629.60"/>
    </edge>
    <edge id=":40_5" function="internal">
        <lane id=":40_5_0" index="0" disallow="pedestrian" speed="8.15" length="19.17" shape="523.77,630.20 517.41,632.95 513.45,632.21 511.88,628.00 512.28,624.30"/>
    </edge>
    <edge id=":40_15" function="internal">
        <lane id=":40_15_0" index="0" disallow="pedestrian" speed="6.58" length="4.43" shape="521.50,637.74 521.60,639.37 523.16,641.69"/>
    </edge>
    <edge id=":40_16" function="internal">
        <lane id=":40_16_0" index="0" disallow="pedestrian" speed="13.34" length="4.02" shape="501.15,629.60 497.81,627.37"/>
    </edge>
    <edge id=":40_17" function="internal">
        <lane id=":40_17_0" index="0" disallow="pedestrian" speed="8.15" length="4.02" shape="512.28,624.30 512.71,620.30"/>
    </edge>
    <edge id=":40_6" function="internal">
        <lane id=":40_6_0" index="0" disallow="pedestrian" speed="6.47" length="3.14" shape="515.83,620.97 515.48,624.09"/>
    </edge>
    <edge id=":40_7" function="internal">
        <lane id=":40_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.41" shape="515.83,620.97 514.99,627.83 515.54,633.93 517.49,639.29 518.47,640.64"/>
    </edge>
    <edge id=":40_8" function="internal">
        <lane id=":40_8_0" index="0" disallow="pedestrian" speed="9.11" length="21.36" shape="515.83,620.97 513.28,628.06 509.42,631.49 504.27,631.26 501.27,629.45"/>
    </edge>
    <edge id=":40_18" function="internal">
        <lane id=":40_18_0" index="0" disallow="pedestrian" speed="6.47" length="10.86" shape="515.48,624.09 515.29,625.77 516.16,628.45 518.44,629.01 522.13,627.45"/>
    </edge>
    <edge id=":40_19" function="internal">
        <lane id=":40_19_0" index="0" disallow="pedestrian" speed="13.89" length="4.04" shape="518.47,640.64 520.85,643.90"/>
    </edge>
    <edge id=":40_20" function="internal">
        <lane id=":40_20_0" index="0" disallow="pedestrian" speed="9.11" length="4.04" shape="501.27,629.45 497.81,627.37"/>
    </edge>
    <edge id=":40_9" function="internal">
        <lane id=":40_9_0" index="0" disallow="pedestrian" speed="6.18" length="6.70" shape="501.82,622.38 504.60,624.06 506.82,624.16 507.75,623.33"/>
    </edge>
    <edge id=":40_10" function="internal">
        <lane id=":40_10_0" index="0" disallow="pedestrian" speed="11.53" length="18.16" shape="501.82,622.38 507.69,626.40 513.03,628.58 517.84,628.93 518.27,628.78"/>
    </edge>
    <edge id=":40_11" function="internal">
        <lane id=":40_11_0" index="0" disallow="pedestrian" speed="13.89" length="28.60" shape="501.82,622.38 508.49,627.74 512.96,631.52 517.20,635.56 523.16,641.69"/>
        <lane id=":40_11_1" index="1" disallow="pedestrian" speed="13.89" length="28.60" shape="499.82,624.88 506.38,630.16 510.80,633.88 514.98,637.86 520.85,643.90"/>
    </edge>
    <edge id=":40_21" function="internal">
        <lane id=":40_21_0" index="0" disallow="pedestrian" speed="6.18" length="4.22" shape="507.75,623.33 508.48,622.68 509.58,619.63"/>
    </edge>
    <edge id=":40_22" function="internal">
        <lane id=":40_22_0" index="0" disallow="pedestrian" speed="11.53" length="4.08" shape="518.27,628.78 522.13,627.45"/>
    </edge>
    <edge id=":40_c0" function="crossing" crossingEdges="64 -64">
        <lane id=":40_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="522.93,639.14 513.68,647.99" outlineShape="524.31,640.58 515.07,649.43 510.99,647.80 513.62,650.82 515.00,649.50 512.30,646.54 521.55,637.69 523.62,636.64 523.23,637.39 523.14,638.44 523.50,639.50"/>
    </edge>
    <edge id=":40_c1" function="crossing" crossingEdges="-41 41">
        <lane id=":40_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="519.59,627.10 524.50,635.35" outlineShape="521.31,626.08 526.22,634.33 524.77,635.33 523.77,636.35 523.30,637.25 522.78,636.37 517.88,628.12 517.36,626.20 517.51,626.56 518.37,627.04 519.63,626.88"/>
    </edge>
    <edge id=":40_c2" function="crossing" crossingEdges="65 -65">
        <lane id=":40_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="507.59,621.25 516.98,623.26" outlineShape="508.01,619.30 517.40,621.30 517.50,621.32 517.40,621.30 517.02,623.70 517.06,625.32 516.56,625.21 507.18,623.21 505.22,622.40 506.17,622.32 506.95,621.78 507.56,620.77"/>
    </edge>
    <edge id=":40_c3" function="crossing" crossingEdges="69 -69">
        <lane id=":40_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="498.37,629.87 504.38,622.39" outlineShape="496.81,628.62 502.83,621.14 504.11,622.00 505.22,622.40 506.17,622.32 506.95,621.78 505.94,623.65 499.92,631.12 499.83,631.25"/>
    </edge>
    <edge id=":40_w0" function="walkingarea">
        <lane id=":40_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.85" width="4.00" shape="496.81,628.62 495.55,630.18 513.62,650.82 515.07,649.43 511.14,645.02 508.47,641.52 506.39,638.53 504.21,635.65 501.24,632.48"/>
    </edge>
    <edge id=":40_w1" function="walkingarea">
        <lane id=":40_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.94" width="4.00" shape="524.31,640.58 525.76,639.20 527.24,636.05 526.22,634.33 524.77,635.33 523.77,636.35 523.23,637.39 523.14,638.44 523.50,639.50"/>
    </edge>
    <edge id=":40_w2" function="walkingarea">
        <lane id=":40_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.93" width="4.00" shape="521.31,626.08 520.29,624.36 519.36,621.72 517.40,621.30 517.02,623.70 517.06,625.45 517.51,626.56 518.37,627.04 519.63,626.88"/>
    </edge>
    <edge id=":40_w3" function="walkingarea">
        <lane id=":40_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="508.01,619.30 506.06,618.88 504.08,619.58 502.83,621.14 504.11,622.00 505.22,622.40 506.17,622.32 506.95,621.78 507.56,620.77"/>
    </edge>
    <edge id=":415_w0" function="walkingarea">
        <lane id=":415_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="1078.30,276.29 1080.27,276.61 1063.69,273.95 1065.66,274.27"/>
    </edge>
    <edge id=":417_w0" function="walkingarea">
        <lane id=":417_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="1279.42,1098.54 1277.94,1099.88 1290.36,1088.58 1288.88,1089.92"/>
    </edge>
    <edge id=":423_w0" function="walkingarea">
        <lane id=":423_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="1072.55,1115.57 1070.67,1114.90 1083.48,1119.47 1081.59,1118.80"/>
    </edge>
    <edge id=":428_w0" function="walkingarea">
        <lane id=":428_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="551.64,-1.51 553.41,-2.45 541.41,3.95 543.17,3.01"/>
    </edge>
    <edge id=":43_0" function="internal">
        <lane id=":43_0_0" index="0" disallow="pedestrian" speed="6.47" length="7.53" shape="853.05,431.52 851.07,431.89 849.56,432.79 848.52,434.20 847.95,436.13"/>
        <lane id=":43_0_1" index="1" disallow="pedestrian" speed="8.00" length="11.96" shape="852.88,428.32 849.74,428.92 847.34,430.34 845.69,432.58 844.79,435.64"/>
    </edge>
    <edge id=":43_2" function="internal">
        <lane id=":43_2_0" index="0" disallow="pedestrian" speed="9.87" length="18.69" shape="838.46,434.67 839.86,430.75 842.70,427.85 846.99,425.98 852.71,425.13"/>
    </edge>
    <edge id=":43_c0" function="crossing" crossingEdges="337 -337">
        <lane id=":43_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="850.63,423.63 851.13,433.22" outlineShape="852.63,423.53 853.13,433.12 852.16,433.25 851.34,433.55 850.67,434.01 850.14,434.63 849.76,435.42 849.14,433.32 848.63,423.74 848.65,423.99"/>
    </edge>
    <edge id=":43_w0" function="walkingarea">
        <lane id=":43_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.06" width="4.00" shape="849.53,436.37 851.51,436.67 853.23,435.11 853.13,433.12 852.16,433.25 851.34,433.55 850.67,434.01 850.14,434.63 849.76,435.42"/>
    </edge>
    <edge id=":43_w1" function="walkingarea">
        <lane id=":43_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.61" width="4.00" shape="852.63,423.53 852.52,421.53 847.64,422.11 843.54,423.30 840.21,425.09 837.66,427.50 835.89,430.51 834.90,434.13 836.88,434.43 837.75,431.31 839.32,428.70 841.60,426.63 844.57,425.07 848.25,424.04"/>
    </edge>
    <edge id=":430_w0" function="walkingarea">
        <lane id=":430_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="520.28,204.63 519.45,202.81 525.07,215.19 524.25,213.37"/>
    </edge>
    <edge id=":446_w0" function="walkingarea">
        <lane id=":446_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="746.15,16.78 747.75,17.98 734.33,7.88 735.93,9.08"/>
    </edge>
    <edge id=":45_0" function="internal">
        <lane id=":45_0_0" index="0" disallow="pedestrian" speed="8.17" length="7.56" shape="727.81,961.67 725.56,961.41 723.24,962.21 720.99,963.95"/>
    </edge>
    <edge id=":45_1" function="internal">
        <lane id=":45_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.18" shape="727.81,961.67 722.01,959.71 717.72,958.49 713.37,957.44 707.42,956.00"/>
    </edge>
    <edge id=":45_2" function="internal">
        <lane id=":45_2_0" index="0" disallow="pedestrian" speed="12.65" length="2.86" shape="727.81,961.67 725.42,960.09"/>
    </edge>
    <edge id=":45_13" function="internal">
        <lane id=":45_13_0" index="0" disallow="pedestrian" speed="8.17" length="4.02" shape="720.99,963.95 720.84,964.07 718.36,966.99"/>
    </edge>
    <edge id=":45_14" function="internal">
        <lane id=":45_14_0" index="0" disallow="pedestrian" speed="12.65" length="18.55" shape="725.42,960.09 724.80,959.67 722.16,955.97 719.90,950.54 718.01,943.41"/>
    </edge>
    <edge id=":45_3" function="internal">
        <lane id=":45_3_0" index="0" disallow="pedestrian" speed="11.08" length="12.16" shape="721.14,942.74 722.54,947.51 724.47,951.25 726.48,953.45"/>
    </edge>
    <edge id=":45_4" function="internal">
        <lane id=":45_4_0" index="0" disallow="pedestrian" speed="13.89" length="21.05" shape="721.14,942.74 722.23,950.19 722.13,956.71 720.84,962.31 720.26,963.42"/>
    </edge>
    <edge id=":45_5" function="internal">
        <lane id=":45_5_0" index="0" disallow="pedestrian" speed="9.11" length="7.61" shape="721.14,942.74 721.69,950.18 721.63,950.31"/>
    </edge>
    <edge id=":45_15" function="internal">
        <lane id=":45_15_0" index="0" disallow="pedestrian" speed="11.08" length="4.13" shape="726.48,953.45 726.94,953.96 729.95,955.64"/>
    </edge>
    <edge id=":45_16" function="internal">
        <lane id=":45_16_0" index="0" disallow="pedestrian" speed="13.89" length="4.04" shape="720.26,963.42 718.36,966.99"/>
    </edge>
    <edge id=":45_17" function="internal">
        <lane id=":45_17_0" index="0" disallow="pedestrian" speed="9.11" length="17.59" shape="721.63,950.31 719.59,954.87 714.83,956.81 707.42,956.00"/>
    </edge>
    <edge id=":45_6" function="internal">
        <lane id=":45_6_0" index="0" disallow="pedestrian" speed="6.19" length="6.64" shape="708.96,949.79 712.16,950.14 714.21,949.30 714.71,948.20"/>
    </edge>
    <edge id=":45_7" function="internal">
        <lane id=":45_7_0" index="0" disallow="pedestrian" speed="13.89" length="21.64" shape="708.96,949.79 715.26,951.30 719.57,952.33 723.83,953.55 729.95,955.64"/>
        <lane id=":45_7_1" index="1" disallow="pedestrian" speed="13.89" length="21.64" shape="708.19,952.89 714.39,954.39 718.65,955.40 722.84,956.60 728.88,958.65"/>
    </edge>
    <edge id=":45_9" function="internal">
        <lane id=":45_9_0" index="0" disallow="pedestrian" speed="8.65" length="7.00" shape="708.19,952.89 714.80,955.21"/>
    </edge>
    <edge id=":45_18" function="internal">
        <lane id=":45_18_0" index="0" disallow="pedestrian" speed="6.19" length="4.22" shape="714.71,948.20 715.12,947.28 714.88,944.07"/>
    </edge>
    <edge id=":45_19" function="internal">
        <lane id=":45_19_0" index="0" disallow="pedestrian" speed="8.65" length="14.69" shape="714.80,955.21 715.31,955.39 719.39,958.58 720.40,962.44 718.36,966.99"/>
    </edge>
    <edge id=":45_10" function="internal">
        <lane id=":45_10_0" index="0" disallow="pedestrian" speed="7.29" length="11.01" shape="715.78,965.10 716.88,962.31 715.85,959.86 712.70,957.76 711.22,957.27"/>
    </edge>
    <edge id=":45_11" function="internal">
        <lane id=":45_11_0" index="0" disallow="pedestrian" speed="13.89" length="18.40" shape="715.78,965.10 717.91,961.02 718.99,956.04 719.02,950.17 718.60,947.37"/>
    </edge>
    <edge id=":45_12" function="internal">
        <lane id=":45_12_0" index="0" disallow="pedestrian" speed="9.43" length="3.04" shape="715.78,965.10 717.78,962.81"/>
    </edge>
    <edge id=":45_20" function="internal">
        <lane id=":45_20_0" index="0" disallow="pedestrian" speed="7.29" length="4.01" shape="711.22,957.27 707.42,956.00"/>
    </edge>
    <edge id=":45_21" function="internal">
        <lane id=":45_21_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="718.60,947.37 718.01,943.41"/>
    </edge>
    <edge id=":45_22" function="internal">
        <lane id=":45_22_0" index="0" disallow="pedestrian" speed="9.43" length="12.64" shape="717.78,962.81 719.01,961.39 722.27,959.08 725.56,958.17 728.88,958.65"/>
    </edge>
    <edge id=":45_c0" function="crossing" crossingEdges="236 -236">
        <lane id=":45_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="728.60,953.46 725.38,962.50" outlineShape="730.48,954.13 727.27,963.17 726.14,962.98 724.96,963.18 723.72,963.78 722.47,964.73 727.04,951.87 728.68,953.24"/>
    </edge>
    <edge id=":45_c1" function="crossing" crossingEdges="-46 46">
        <lane id=":45_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="713.73,946.36 723.12,944.36" outlineShape="713.32,944.41 722.80,942.38 723.50,945.42 723.81,946.26 723.54,946.32 714.15,948.32 712.04,948.37 712.87,947.91 713.36,947.10 713.51,945.93"/>
    </edge>
    <edge id=":45_c2" function="crossing" crossingEdges="-74 74">
        <lane id=":45_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="708.97,958.04 711.29,948.72" outlineShape="707.03,957.55 709.38,948.14 710.87,948.48 712.04,948.37 712.87,947.91 713.36,947.10 713.23,949.21 710.91,958.52 710.85,958.76 710.12,958.46"/>
    </edge>
    <edge id=":45_c3" function="crossing" crossingEdges="234 -234">
        <lane id=":45_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="720.84,966.31 715.66,962.54" outlineShape="719.66,967.93 714.49,964.16 714.41,964.10 715.09,962.86 714.96,961.64 714.15,960.58 716.84,960.93 722.01,964.70 722.29,964.90 721.07,966.15"/>
    </edge>
    <edge id=":45_w0" function="walkingarea">
        <lane id=":45_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.41" width="4.00" shape="719.66,967.93 721.27,969.11 726.60,965.06 727.27,963.17 726.14,962.98 724.96,963.18 723.72,963.78 722.42,964.77 721.07,966.15"/>
    </edge>
    <edge id=":45_w1" function="walkingarea">
        <lane id=":45_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.70" width="4.00" shape="730.48,954.13 731.15,952.24 724.66,941.99 722.70,942.41 723.50,945.42 724.49,948.02 725.68,950.18 727.08,951.92 728.68,953.24"/>
    </edge>
    <edge id=":45_w2" function="walkingarea">
        <lane id=":45_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="713.32,944.41 711.36,944.83 709.84,946.30 709.35,948.24 710.87,948.48 712.04,948.37 712.87,947.91 713.36,947.10 713.51,945.93"/>
    </edge>
    <edge id=":45_w3" function="walkingarea">
        <lane id=":45_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.35" width="4.00" shape="707.03,957.55 706.54,959.49 712.87,962.98 714.49,964.16 715.09,962.86 714.96,961.64 714.09,960.50 712.47,959.44 710.12,958.46"/>
    </edge>
    <edge id=":451_w0" function="walkingarea">
        <lane id=":451_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="0.19,478.59 0.31,476.59 -0.49,490.17 -0.38,488.17"/>
    </edge>
    <edge id=":47_0" function="internal">
        <lane id=":47_0_0" index="0" disallow="pedestrian" speed="13.89" length="20.31" shape="812.84,834.27 807.66,831.17 804.12,828.81 800.38,827.12 794.58,825.99"/>
    </edge>
    <edge id=":47_1" function="internal">
        <lane id=":47_1_0" index="0" disallow="pedestrian" speed="9.16" length="26.96" shape="812.84,834.27 806.20,829.55 803.92,824.73 806.01,819.84 812.46,814.85"/>
    </edge>
    <edge id=":47_2" function="internal">
        <lane id=":47_2_0" index="0" disallow="pedestrian" speed="6.17" length="7.26" shape="815.68,820.38 812.95,822.50 812.06,824.57 812.72,825.97"/>
        <lane id=":47_2_1" index="1" disallow="pedestrian" speed="7.81" length="15.16" shape="814.07,817.62 809.48,821.17 807.99,824.65 809.61,828.08 811.06,829.11"/>
    </edge>
    <edge id=":47_4" function="internal">
        <lane id=":47_4_0" index="0" disallow="pedestrian" speed="13.89" length="21.92" shape="814.07,817.62 808.56,821.34 804.61,824.25 800.53,825.93 794.58,825.99"/>
    </edge>
    <edge id=":47_7" function="internal">
        <lane id=":47_7_0" index="0" disallow="pedestrian" speed="6.17" length="4.17" shape="812.72,825.97 813.03,826.61 815.84,828.62"/>
        <lane id=":47_7_1" index="1" disallow="pedestrian" speed="7.81" length="4.03" shape="811.06,829.11 814.34,831.45"/>
    </edge>
    <edge id=":47_5" function="internal">
        <lane id=":47_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.93" shape="794.96,822.81 800.55,822.73 804.17,821.07 807.56,818.29 809.18,817.16"/>
    </edge>
    <edge id=":47_6" function="internal">
        <lane id=":47_6_0" index="0" disallow="pedestrian" speed="13.89" length="21.47" shape="794.96,822.81 800.86,823.96 804.86,825.70 808.76,828.16 814.34,831.45"/>
    </edge>
    <edge id=":47_8" function="internal">
        <lane id=":47_8_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="809.18,817.16 812.46,814.85"/>
    </edge>
    <edge id=":47_c0" function="crossing" crossingEdges="96 -96">
        <lane id=":47_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="814.83,826.27 810.33,834.75" outlineShape="816.59,827.20 812.09,835.69 812.05,835.77 812.09,835.69 808.63,833.68 808.56,833.81 813.06,825.33 814.34,823.66 814.09,824.53 814.38,825.43 815.22,826.33"/>
    </edge>
    <edge id=":47_c1" function="crossing" crossingEdges="-57 57">
        <lane id=":47_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="809.93,814.47 814.76,822.77" outlineShape="811.66,813.47 816.49,821.77 815.15,822.70 814.35,823.62 814.09,824.53 814.37,825.40 813.03,823.78 808.20,815.48 808.33,815.71"/>
    </edge>
    <edge id=":47_c2" function="crossing" crossingEdges="-48 48">
        <lane id=":47_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="796.38,827.81 797.13,821.46" outlineShape="794.39,827.58 795.15,821.22 798.97,821.34 799.16,821.29 798.34,828.24"/>
    </edge>
    <edge id=":47_w0" function="walkingarea">
        <lane id=":47_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.32" width="4.00" shape="794.39,827.58 794.16,829.56 811.16,837.45 812.09,835.69 808.47,833.58 805.83,831.81 803.64,830.35 801.37,829.18 798.46,828.26"/>
    </edge>
    <edge id=":47_w1" function="walkingarea">
        <lane id=":47_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="816.59,827.20 817.53,825.44 817.49,823.50 816.49,821.77 815.15,822.70 814.35,823.62 814.09,824.53 814.38,825.43 815.22,826.33"/>
    </edge>
    <edge id=":47_w2" function="walkingarea">
        <lane id=":47_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.50" width="4.00" shape="811.66,813.47 810.65,811.74 795.38,819.24 795.15,821.22 798.97,821.34 801.70,820.71 803.84,819.47 805.89,817.76 808.33,815.71"/>
    </edge>
    <edge id=":51_0" function="internal">
        <lane id=":51_0_0" index="0" disallow="pedestrian" speed="6.96" length="6.97" shape="607.97,738.73 605.76,737.40 603.47,737.36 601.61,738.33"/>
    </edge>
    <edge id=":51_1" function="internal">
        <lane id=":51_1_0" index="0" disallow="pedestrian" speed="13.89" length="13.73" shape="607.97,738.73 598.08,729.20"/>
    </edge>
    <edge id=":51_7" function="internal">
        <lane id=":51_7_0" index="0" disallow="pedestrian" speed="6.96" length="4.07" shape="601.61,738.33 601.11,738.60 598.67,741.11"/>
    </edge>
    <edge id=":51_2" function="internal">
        <lane id=":51_2_0" index="0" disallow="pedestrian" speed="13.89" length="13.39" shape="602.70,724.77 612.26,733.98"/>
        <lane id=":51_2_1" index="1" disallow="pedestrian" speed="13.89" length="13.39" shape="600.39,726.98 610.11,736.35"/>
    </edge>
    <edge id=":51_4" function="internal">
        <lane id=":51_4_0" index="0" disallow="pedestrian" speed="8.84" length="3.01" shape="600.39,726.98 601.99,729.53"/>
    </edge>
    <edge id=":51_8" function="internal">
        <lane id=":51_8_0" index="0" disallow="pedestrian" speed="8.84" length="12.63" shape="601.99,729.53 602.21,729.88 602.53,733.20 601.35,736.95 598.67,741.11"/>
    </edge>
    <edge id=":51_5" function="internal">
        <lane id=":51_5_0" index="0" disallow="pedestrian" speed="6.69" length="8.57" shape="596.15,739.14 597.31,737.14 597.63,735.19 597.12,733.28 595.77,731.41"/>
    </edge>
    <edge id=":51_6" function="internal">
        <lane id=":51_6_0" index="0" disallow="pedestrian" speed="8.37" length="16.44" shape="596.15,739.14 599.67,735.58 603.18,733.93 606.66,734.19 610.11,736.35"/>
    </edge>
    <edge id=":51_c0" function="crossing" crossingEdges="-52 52">
        <lane id=":51_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="611.85,731.45 605.41,738.57" outlineShape="613.33,732.79 606.90,739.91 605.85,739.20 604.76,738.92 603.62,739.07 602.93,739.41 603.93,737.23 610.36,730.11 613.40,732.72 614.67,731.31 605.30,722.28 603.86,723.66 606.62,726.55 610.36,730.11"/>
    </edge>
    <edge id=":51_c1" function="crossing" crossingEdges="-64 64">
        <lane id=":51_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="596.00,733.96 605.24,725.11" outlineShape="594.61,732.52 603.86,723.66 606.62,726.55 595.52,737.19 595.88,736.22 595.97,735.27 595.79,734.34 595.34,733.42"/>
    </edge>
    <edge id=":51_c2" function="crossing" crossingEdges="97 -97">
        <lane id=":51_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="601.16,740.53 596.13,736.58" outlineShape="599.93,742.10 594.89,738.15 595.52,737.18 595.88,736.22 595.97,735.27 595.79,734.34 595.34,733.42 602.96,739.39 602.43,739.65 601.20,740.66"/>
    </edge>
    <edge id=":51_w0" function="walkingarea">
        <lane id=":51_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.39" width="4.00" shape="599.93,742.10 601.50,743.33 605.56,741.40 606.90,739.91 605.85,739.20 604.76,738.92 603.62,739.07 602.43,739.65 601.20,740.66"/>
    </edge>
    <edge id=":51_w1" function="walkingarea">
        <lane id=":51_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.18" width="4.00" shape="610.36,730.11 613.33,732.79 614.67,731.31 605.30,722.28 603.86,723.66 606.62,726.55"/>
    </edge>
    <edge id=":51_w2" function="walkingarea">
        <lane id=":51_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.25" width="4.00" shape="594.61,732.52 593.17,733.90 593.32,736.92 594.89,738.15 595.52,737.18 595.88,736.22 595.97,735.27 595.79,734.34 595.34,733.42"/>
    </edge>
    <edge id=":55_0" function="internal">
        <lane id=":55_0_0" index="0" disallow="pedestrian" speed="13.89" length="26.58" shape="608.36,931.28 602.01,930.45 596.55,931.20 590.50,932.92 582.39,935.00"/>
    </edge>
    <edge id=":55_1" function="internal">
        <lane id=":55_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.36" shape="608.36,931.28 601.96,929.29 596.66,926.48 591.46,922.18 588.10,918.60"/>
    </edge>
    <edge id=":55_2" function="internal">
        <lane id=":55_2_0" index="0" disallow="pedestrian" speed="8.48" length="17.47" shape="608.36,931.28 602.95,928.98 600.56,925.54 601.20,920.95 602.69,918.62"/>
    </edge>
    <edge id=":55_13" function="internal">
        <lane id=":55_13_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="588.10,918.60 585.35,915.68"/>
    </edge>
    <edge id=":55_14" function="internal">
        <lane id=":55_14_0" index="0" disallow="pedestrian" speed="8.48" length="4.03" shape="602.69,918.62 604.86,915.23"/>
    </edge>
    <edge id=":55_3" function="internal">
        <lane id=":55_3_0" index="0" disallow="pedestrian" speed="6.19" length="6.57" shape="607.33,917.26 605.66,919.98 605.53,922.18 606.28,923.08"/>
    </edge>
    <edge id=":55_4" function="internal">
        <lane id=":55_4_0" index="0" disallow="pedestrian" speed="13.89" length="30.21" shape="607.33,917.26 602.68,922.37 597.55,926.30 590.91,929.37 581.72,931.88"/>
    </edge>
    <edge id=":55_5" function="internal">
        <lane id=":55_5_0" index="0" disallow="pedestrian" speed="10.10" length="22.07" shape="607.33,917.26 602.23,921.69 596.87,922.91 591.24,920.91 588.37,918.36"/>
    </edge>
    <edge id=":55_15" function="internal">
        <lane id=":55_15_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" shape="606.28,923.08 606.95,923.88 609.91,925.07"/>
    </edge>
    <edge id=":55_16" function="internal">
        <lane id=":55_16_0" index="0" disallow="pedestrian" speed="10.10" length="4.03" shape="588.37,918.36 585.35,915.68"/>
    </edge>
    <edge id=":55_6" function="internal">
        <lane id=":55_6_0" index="0" disallow="pedestrian" speed="8.97" length="16.26" shape="587.76,913.57 592.41,917.74 596.81,919.40 600.96,918.57 601.77,917.87"/>
    </edge>
    <edge id=":55_7" function="internal">
        <lane id=":55_7_0" index="0" disallow="pedestrian" speed="13.89" length="26.51" shape="587.76,913.57 592.12,918.57 596.21,922.51 601.43,925.62 609.13,928.17"/>
    </edge>
    <edge id=":55_8" function="internal">
        <lane id=":55_8_0" index="0" disallow="pedestrian" speed="9.13" length="22.10" shape="587.76,913.57 592.10,920.08 592.55,925.30 589.09,929.23 585.52,930.51"/>
    </edge>
    <edge id=":55_17" function="internal">
        <lane id=":55_17_0" index="0" disallow="pedestrian" speed="8.97" length="4.06" shape="601.77,917.87 604.86,915.23"/>
    </edge>
    <edge id=":55_18" function="internal">
        <lane id=":55_18_0" index="0" disallow="pedestrian" speed="9.13" length="4.04" shape="585.52,930.51 581.72,931.88"/>
    </edge>
    <edge id=":55_9" function="internal">
        <lane id=":55_9_0" index="0" disallow="pedestrian" speed="6.18" length="6.96" shape="580.37,925.62 583.52,924.49 585.00,922.81 584.88,921.43"/>
    </edge>
    <edge id=":55_10" function="internal">
        <lane id=":55_10_0" index="0" disallow="pedestrian" speed="13.89" length="23.25" shape="580.37,925.62 588.79,923.90 595.11,922.27 600.18,919.72 601.95,918.02"/>
    </edge>
    <edge id=":55_11" function="internal">
        <lane id=":55_11_0" index="0" disallow="pedestrian" speed="13.89" length="29.28" shape="580.37,925.62 589.07,923.72 595.18,922.84 601.28,923.21 609.91,925.07"/>
        <lane id=":55_11_1" index="1" disallow="pedestrian" speed="13.89" length="29.28" shape="581.05,928.75 589.31,926.93 595.13,926.08 600.93,926.41 609.13,928.17"/>
    </edge>
    <edge id=":55_19" function="internal">
        <lane id=":55_19_0" index="0" disallow="pedestrian" speed="6.18" length="4.20" shape="584.88,921.43 584.81,920.58 582.95,917.80"/>
    </edge>
    <edge id=":55_20" function="internal">
        <lane id=":55_20_0" index="0" disallow="pedestrian" speed="13.89" length="4.03" shape="601.95,918.02 604.86,915.23"/>
    </edge>
    <edge id=":55_c0" function="crossing" crossingEdges="74 -74">
        <lane id=":55_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="608.36,923.03 606.03,932.35" outlineShape="610.30,923.52 607.95,932.93 604.03,932.10 604.09,931.86 606.42,922.55 607.30,920.63 607.36,921.58 607.88,922.38 608.86,923.02"/>
    </edge>
    <edge id=":55_c1" function="crossing" crossingEdges="-56 56">
        <lane id=":55_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="602.35,915.76 607.30,919.82" outlineShape="603.62,914.21 608.57,918.28 607.70,919.53 607.30,920.63 607.36,921.58 607.88,922.38 606.03,921.37 601.08,917.30 600.47,916.80 601.45,916.31"/>
    </edge>
    <edge id=":55_c2" function="crossing" crossingEdges="78 -78">
        <lane id=":55_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="583.07,920.36 590.28,914.01" outlineShape="581.75,918.86 588.96,912.51 589.03,912.44 591.67,915.18 591.85,915.29 591.60,915.51 584.40,921.86 582.58,922.97 583.11,922.19 583.15,921.24 582.70,920.13"/>
    </edge>
    <edge id=":55_c3" function="crossing" crossingEdges="82 -82">
        <lane id=":55_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="584.68,936.15 581.99,923.63" outlineShape="582.73,936.57 580.04,924.05 581.56,923.59 582.58,922.97 583.11,922.19 583.15,921.24 583.95,923.21 586.64,935.73 586.60,935.54"/>
    </edge>
    <edge id=":55_w0" function="walkingarea">
        <lane id=":55_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.34" width="4.00" shape="582.73,936.57 583.15,938.52 607.49,934.77 607.97,932.83 602.67,931.85 598.70,931.83 595.39,932.53 592.07,933.72 588.07,935.15"/>
    </edge>
    <edge id=":55_w1" function="walkingarea">
        <lane id=":55_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="610.30,923.52 610.78,921.57 610.11,919.55 608.57,918.28 607.70,919.53 607.30,920.63 607.36,921.58 607.88,922.38 608.86,923.02"/>
    </edge>
    <edge id=":55_w2" function="walkingarea">
        <lane id=":55_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.29" width="4.00" shape="603.62,914.21 602.08,912.94 590.46,911.19 588.96,912.51 591.67,915.18 594.28,916.89 596.78,917.65 599.17,917.46 601.45,916.31"/>
    </edge>
    <edge id=":55_w3" function="walkingarea">
        <lane id=":55_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="581.75,918.86 580.25,920.18 579.62,922.10 580.04,924.05 581.56,923.59 582.58,922.97 583.11,922.19 583.15,921.24 582.70,920.13"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.94" shape="833.42,530.87 832.45,536.91 831.39,541.02 829.52,544.80 826.14,549.87"/>
        <lane id=":6_0_1" index="1" disallow="pedestrian" speed="13.89" length="19.94" shape="830.25,530.39 829.36,536.00 828.38,539.81 826.65,543.33 823.51,548.04"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" disallow="pedestrian" speed="8.49" length="4.34" shape="830.25,530.39 828.88,534.51"/>
    </edge>
    <edge id=":6_8" function="internal">
        <lane id=":6_8_0" index="0" disallow="pedestrian" speed="8.49" length="15.42" shape="828.88,534.51 828.62,535.27 825.59,537.84 821.15,538.12 815.30,536.09"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" disallow="pedestrian" speed="6.25" length="5.86" shape="816.70,533.21 819.47,534.10 821.60,533.76 822.14,533.19"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" disallow="pedestrian" speed="8.73" length="15.10" shape="816.70,533.21 821.94,536.48 824.82,540.03 825.35,543.89 825.16,544.31"/>
    </edge>
    <edge id=":6_9" function="internal">
        <lane id=":6_9_0" index="0" disallow="pedestrian" speed="6.25" length="4.27" shape="822.14,533.19 823.08,532.20 823.93,529.42"/>
    </edge>
    <edge id=":6_10" function="internal">
        <lane id=":6_10_0" index="0" disallow="pedestrian" speed="8.73" length="4.08" shape="825.16,544.31 823.51,548.04"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" disallow="pedestrian" speed="6.59" length="6.26" shape="818.27,544.37 819.43,541.94 819.32,539.75 818.52,538.62"/>
    </edge>
    <edge id=":6_6" function="internal">
        <lane id=":6_6_0" index="0" disallow="pedestrian" speed="13.89" length="16.98" shape="818.27,544.37 820.92,540.38 822.36,537.40 823.18,534.16 823.93,529.42"/>
        <lane id=":6_6_1" index="1" disallow="pedestrian" speed="13.89" length="16.98" shape="820.89,546.20 823.79,541.85 825.37,538.61 826.27,535.08 827.09,529.90"/>
    </edge>
    <edge id=":6_11" function="internal">
        <lane id=":6_11_0" index="0" disallow="pedestrian" speed="6.59" length="4.15" shape="818.52,538.62 817.94,537.80 815.30,536.09"/>
    </edge>
    <edge id=":6_c0" function="crossing" crossingEdges="44 -44">
        <lane id=":6_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="822.04,531.15 834.69,533.09" outlineShape="822.35,529.17 835.00,531.11 836.33,535.37 836.97,531.42 835.00,531.11 834.39,535.07 821.74,533.13 819.81,532.40 820.75,532.15 821.48,531.53 822.01,530.54"/>
    </edge>
    <edge id=":6_c1" function="crossing" crossingEdges="42 -42">
        <lane id=":6_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="816.40,538.41 819.19,532.65" outlineShape="814.60,537.53 817.39,531.77 818.71,532.27 819.83,532.40 820.75,532.15 821.48,531.53 820.99,533.52 818.20,539.28 817.66,540.40 817.62,540.19 817.02,539.24 816.02,538.35"/>
    </edge>
    <edge id=":6_c2" function="crossing" crossingEdges="-7 7">
        <lane id=":6_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="828.59,549.15 818.11,541.81" outlineShape="827.45,550.79 816.96,543.45 816.88,543.39 817.59,542.29 817.81,541.21 817.62,540.19 817.10,539.35 819.26,540.17 829.74,547.52"/>
    </edge>
    <edge id=":6_w0" function="walkingarea">
        <lane id=":6_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.65" width="4.00" shape="827.45,550.79 829.08,551.94 831.56,548.26 833.34,545.18 834.61,542.31 835.53,539.31 836.26,535.80 836.97,531.42 835.00,531.11 834.30,535.59 833.67,538.93 832.89,541.62 831.74,544.17 829.99,547.06"/>
    </edge>
    <edge id=":6_w1" function="walkingarea">
        <lane id=":6_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="822.35,529.17 820.37,528.87 818.27,529.97 817.39,531.77 818.71,532.27 819.83,532.40 820.75,532.15 821.48,531.53 822.01,530.54"/>
    </edge>
    <edge id=":6_w2" function="walkingarea">
        <lane id=":6_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.80" width="4.00" shape="814.60,537.53 813.73,539.33 815.32,542.30 816.96,543.45 817.59,542.29 817.81,541.21 817.62,540.19 817.02,539.24 816.02,538.35"/>
    </edge>
    <edge id=":60_0" function="internal">
        <lane id=":60_0_0" index="0" disallow="pedestrian" speed="6.27" length="5.74" shape="1014.59,749.02 1012.15,747.52 1010.01,747.33 1009.39,747.71"/>
    </edge>
    <edge id=":60_1" function="internal">
        <lane id=":60_1_0" index="0" disallow="pedestrian" speed="13.30" length="15.46" shape="1014.59,749.02 1010.12,745.89 1005.63,743.89 1001.12,743.05 1000.62,743.08"/>
    </edge>
    <edge id=":60_2" function="internal">
        <lane id=":60_2_0" index="0" disallow="pedestrian" speed="13.89" length="25.65" shape="1016.63,746.56 997.77,729.18"/>
    </edge>
    <edge id=":60_12" function="internal">
        <lane id=":60_12_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="1009.39,747.71 1008.18,748.44 1006.64,750.86"/>
    </edge>
    <edge id=":60_13" function="internal">
        <lane id=":60_13_0" index="0" disallow="pedestrian" speed="13.30" length="4.03" shape="1000.62,743.08 996.59,743.35"/>
    </edge>
    <edge id=":60_3" function="internal">
        <lane id=":60_3_0" index="0" disallow="pedestrian" speed="13.89" length="25.55" shape="1002.25,724.61 1007.57,730.52 1010.99,735.31 1014.15,739.61 1018.68,744.10"/>
    </edge>
    <edge id=":60_4" function="internal">
        <lane id=":60_4_0" index="0" disallow="pedestrian" speed="12.55" length="22.55" shape="1000.01,726.89 1004.95,732.84 1007.71,738.81 1008.27,744.82 1007.70,746.95"/>
    </edge>
    <edge id=":60_5" function="internal">
        <lane id=":60_5_0" index="0" disallow="pedestrian" speed="8.55" length="19.86" shape="1000.01,726.89 1004.84,732.88 1005.89,737.61 1003.14,741.10 1000.42,742.04"/>
    </edge>
    <edge id=":60_14" function="internal">
        <lane id=":60_14_0" index="0" disallow="pedestrian" speed="12.55" length="4.05" shape="1007.70,746.95 1006.64,750.86"/>
    </edge>
    <edge id=":60_15" function="internal">
        <lane id=":60_15_0" index="0" disallow="pedestrian" speed="8.55" length="4.04" shape="1000.42,742.04 996.59,743.35"/>
    </edge>
    <edge id=":60_6" function="internal">
        <lane id=":60_6_0" index="0" disallow="pedestrian" speed="6.18" length="7.61" shape="995.39,737.06 998.80,735.94 1000.34,734.25 1000.07,732.54"/>
    </edge>
    <edge id=":60_7" function="internal">
        <lane id=":60_7_0" index="0" disallow="pedestrian" speed="13.89" length="21.13" shape="995.39,737.06 1001.36,736.63 1007.23,737.67 1013.00,740.15 1015.38,741.81"/>
    </edge>
    <edge id=":60_8" function="internal">
        <lane id=":60_8_0" index="0" disallow="pedestrian" speed="8.12" length="17.43" shape="995.99,740.20 1002.99,739.65 1007.10,741.25 1008.32,744.98 1007.75,746.98"/>
    </edge>
    <edge id=":60_16" function="internal">
        <lane id=":60_16_0" index="0" disallow="pedestrian" speed="6.18" length="4.14" shape="1000.07,732.54 999.99,732.00 997.77,729.18"/>
    </edge>
    <edge id=":60_17" function="internal">
        <lane id=":60_17_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="1015.38,741.81 1018.68,744.10"/>
    </edge>
    <edge id=":60_18" function="internal">
        <lane id=":60_18_0" index="0" disallow="pedestrian" speed="8.12" length="4.04" shape="1007.75,746.98 1006.64,750.86"/>
    </edge>
    <edge id=":60_9" function="internal">
        <lane id=":60_9_0" index="0" disallow="pedestrian" speed="6.53" length="9.34" shape="1003.73,749.55 1004.68,746.05 1003.80,743.86 1001.11,742.95 1000.60,743.00"/>
    </edge>
    <edge id=":60_10" function="internal">
        <lane id=":60_10_0" index="0" disallow="pedestrian" speed="11.62" length="18.67" shape="1003.73,749.55 1005.05,744.50 1004.50,739.42 1002.07,734.31 1000.35,732.26"/>
    </edge>
    <edge id=":60_11" function="internal">
        <lane id=":60_11_0" index="0" disallow="pedestrian" speed="8.49" length="15.40" shape="1003.73,749.55 1006.85,744.33 1010.39,741.68 1014.33,741.60 1015.16,742.08"/>
    </edge>
    <edge id=":60_19" function="internal">
        <lane id=":60_19_0" index="0" disallow="pedestrian" speed="6.53" length="4.02" shape="1000.60,743.00 996.59,743.35"/>
    </edge>
    <edge id=":60_20" function="internal">
        <lane id=":60_20_0" index="0" disallow="pedestrian" speed="11.62" length="4.02" shape="1000.35,732.26 997.77,729.18"/>
    </edge>
    <edge id=":60_21" function="internal">
        <lane id=":60_21_0" index="0" disallow="pedestrian" speed="8.49" length="4.06" shape="1015.16,742.08 1018.68,744.10"/>
    </edge>
    <edge id=":60_c0" function="crossing" crossingEdges="86 -86">
        <lane id=":60_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1018.16,741.59 1012.03,748.98" outlineShape="1019.70,742.87 1013.50,750.33 1012.42,749.47 1011.37,749.08 1010.42,749.09 1009.55,749.50 1010.49,747.70 1016.62,740.31 1016.75,740.17"/>
    </edge>
    <edge id=":60_c1" function="crossing" crossingEdges="84 -84">
        <lane id=":60_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="998.07,731.72 1004.80,724.87" outlineShape="996.58,730.39 1003.44,723.40 1007.36,725.12 1004.77,722.04 1003.51,723.33 1006.23,726.27 999.50,733.12 997.84,734.37 998.33,733.65 998.32,732.70 997.76,731.60"/>
    </edge>
    <edge id=":60_c2" function="crossing" crossingEdges="-61 61">
        <lane id=":60_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="998.86,744.54 997.05,735.11" outlineShape="996.90,744.92 995.09,735.49 996.72,735.04 997.80,734.43 998.33,733.65 998.32,732.78 999.01,734.74 1000.82,744.16 1000.93,744.69 999.22,744.61"/>
    </edge>
    <edge id=":60_c3" function="crossing" crossingEdges="88 -88">
        <lane id=":60_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1008.92,749.69 1003.09,747.07" outlineShape="1008.19,751.56 1002.27,748.90 1002.80,747.26 1002.76,746.02 1002.15,745.16 1001.84,745.03 1003.90,745.25 1009.74,747.87 1011.42,749.09 1010.42,749.09 1009.55,749.50 1008.78,750.31"/>
    </edge>
    <edge id=":60_w0" function="walkingarea">
        <lane id=":60_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="1008.10,751.52 1009.93,752.34 1012.29,751.79 1013.56,750.25 1012.42,749.47 1011.37,749.08 1010.42,749.09 1009.55,749.50 1008.78,750.31"/>
    </edge>
    <edge id=":60_w1" function="walkingarea">
        <lane id=":60_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.31" width="4.00" shape="1019.70,742.87 1020.98,741.33 1004.77,722.04 1003.37,723.47 1007.05,727.43 1009.46,730.65 1011.27,733.46 1013.14,736.21 1015.73,739.24"/>
    </edge>
    <edge id=":60_w2" function="walkingarea">
        <lane id=":60_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="996.65,730.32 995.25,731.75 994.71,733.53 995.09,735.49 996.72,735.04 997.80,734.43 998.33,733.65 998.32,732.70 997.76,731.60"/>
    </edge>
    <edge id=":60_w3" function="walkingarea">
        <lane id=":60_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.19" width="4.00" shape="996.90,744.92 997.27,746.88 1000.44,748.08 1002.27,748.90 1002.80,747.26 1002.76,746.02 1002.15,745.16 1000.97,744.69 999.22,744.61"/>
    </edge>
    <edge id=":68_0" function="internal">
        <lane id=":68_0_0" index="0" disallow="pedestrian" speed="13.89" length="23.62" shape="417.83,563.01 412.57,559.41 408.12,556.83 403.97,553.53 399.59,547.75"/>
        <lane id=":68_0_1" index="1" disallow="pedestrian" speed="13.89" length="23.62" shape="417.83,563.01 412.96,559.10 409.40,555.87 406.18,551.97 402.32,546.07"/>
    </edge>
    <edge id=":68_2" function="internal">
        <lane id=":68_2_0" index="0" disallow="pedestrian" speed="8.50" length="4.94" shape="417.83,563.01 414.49,559.38"/>
    </edge>
    <edge id=":68_7" function="internal">
        <lane id=":68_7_0" index="0" disallow="pedestrian" speed="8.50" length="17.53" shape="414.49,559.38 413.57,558.38 412.82,554.15 415.59,550.32 421.88,546.91"/>
    </edge>
    <edge id=":68_3" function="internal">
        <lane id=":68_3_0" index="0" disallow="pedestrian" speed="6.18" length="11.18" shape="423.06,549.88 420.14,551.53 418.97,553.43 419.53,555.60 421.84,558.03"/>
    </edge>
    <edge id=":68_4" function="internal">
        <lane id=":68_4_0" index="0" disallow="pedestrian" speed="10.77" length="23.12" shape="423.06,549.88 416.22,551.86 410.48,551.88 405.85,549.95 402.32,546.07"/>
    </edge>
    <edge id=":68_5" function="internal">
        <lane id=":68_5_0" index="0" disallow="pedestrian" speed="9.71" length="14.58" shape="405.05,544.40 407.80,547.34 411.53,548.74 416.22,548.59 418.03,548.06"/>
    </edge>
    <edge id=":68_6" function="internal">
        <lane id=":68_6_0" index="0" disallow="pedestrian" speed="13.89" length="22.06" shape="405.05,544.40 408.37,549.55 411.21,553.09 414.66,556.31 419.84,560.52"/>
    </edge>
    <edge id=":68_8" function="internal">
        <lane id=":68_8_0" index="0" disallow="pedestrian" speed="9.71" length="4.02" shape="418.03,548.06 421.88,546.91"/>
    </edge>
    <edge id=":68_c0" function="crossing" crossingEdges="-69 69">
        <lane id=":68_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="421.29,555.53 415.27,563.01" outlineShape="422.84,556.78 416.76,564.34 413.59,561.90 413.71,561.75 419.73,554.27 421.32,552.87 420.93,553.73 421.06,554.67 421.69,555.69"/>
    </edge>
    <edge id=":68_c1" function="crossing" crossingEdges="91 -91">
        <lane id=":68_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="419.43,546.17 421.80,552.11" outlineShape="421.29,545.43 423.66,551.37 422.23,552.08 421.33,552.87 420.93,553.73 421.06,554.66 419.94,552.85 417.57,546.91 417.47,546.66 417.81,546.60"/>
    </edge>
    <edge id=":68_c2" function="crossing" crossingEdges="93 -93">
        <lane id=":68_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="399.27,550.29 407.46,545.27" outlineShape="398.23,548.58 406.41,543.57 407.89,545.36 409.49,546.37 400.51,551.88"/>
    </edge>
    <edge id=":68_w0" function="walkingarea">
        <lane id=":68_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.78" width="4.00" shape="398.23,548.58 396.52,549.63 399.21,553.35 402.05,556.22 405.08,558.57 408.33,560.73 411.82,563.03 415.57,565.82 416.83,564.26 412.60,561.17 409.20,559.11 406.36,557.45 403.77,555.56 401.15,552.81"/>
    </edge>
    <edge id=":68_w1" function="walkingarea">
        <lane id=":68_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="422.84,556.78 424.10,555.22 424.40,553.23 423.66,551.37 422.23,552.08 421.33,552.87 420.93,553.73 421.06,554.67 421.69,555.69"/>
    </edge>
    <edge id=":68_w2" function="walkingarea">
        <lane id=":68_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.37" width="4.00" shape="421.29,545.43 420.54,543.57 408.12,542.52 406.41,543.57 407.89,545.36 409.77,546.56 412.05,547.16 414.73,547.18 417.81,546.60"/>
    </edge>
    <edge id=":77_0" function="internal">
        <lane id=":77_0_0" index="0" disallow="pedestrian" speed="6.22" length="6.13" shape="525.63,852.72 523.34,850.76 521.22,850.26 520.38,850.68"/>
        <lane id=":77_0_1" index="1" disallow="pedestrian" speed="7.79" length="13.01" shape="528.03,850.61 524.27,847.39 520.79,846.57 517.59,848.16 517.05,848.90"/>
    </edge>
    <edge id=":77_2" function="internal">
        <lane id=":77_2_0" index="0" disallow="pedestrian" speed="10.07" length="19.86" shape="528.03,850.61 523.86,845.17 521.56,840.42 521.12,836.37 522.55,833.01"/>
    </edge>
    <edge id=":77_8" function="internal">
        <lane id=":77_8_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" shape="520.38,850.68 519.27,851.23 517.49,853.67"/>
        <lane id=":77_8_1" index="1" disallow="pedestrian" speed="7.79" length="4.04" shape="517.05,848.90 514.67,852.16"/>
    </edge>
    <edge id=":77_3" function="internal">
        <lane id=":77_3_0" index="0" disallow="pedestrian" speed="8.94" length="15.46" shape="525.07,834.98 524.25,837.30 524.87,840.32 526.93,844.06 530.43,848.49"/>
    </edge>
    <edge id=":77_4" function="internal">
        <lane id=":77_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.23" shape="525.07,834.98 521.95,839.97 520.75,843.94 519.81,848.10 517.49,853.67"/>
        <lane id=":77_4_1" index="1" disallow="pedestrian" speed="13.89" length="20.23" shape="525.07,834.98 521.51,839.74 519.33,843.20 517.42,846.85 514.67,852.16"/>
    </edge>
    <edge id=":77_6" function="internal">
        <lane id=":77_6_0" index="0" disallow="pedestrian" speed="13.89" length="20.69" shape="511.85,850.65 514.64,845.28 516.65,841.47 518.94,837.84 522.55,833.01"/>
    </edge>
    <edge id=":77_7" function="internal">
        <lane id=":77_7_0" index="0" disallow="pedestrian" speed="9.09" length="23.72" shape="511.85,850.65 515.91,845.09 520.36,842.88 525.20,844.01 530.43,848.49"/>
    </edge>
    <edge id=":77_c0" function="crossing" crossingEdges="-78 78">
        <lane id=":77_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="530.31,845.94 523.11,852.28" outlineShape="531.63,847.44 524.43,853.78 524.35,853.85 523.38,852.78 522.38,852.23 521.43,852.11 520.54,852.44 521.79,850.78 528.99,844.44 529.10,844.34 529.38,844.73"/>
    </edge>
    <edge id=":77_c1" function="crossing" crossingEdges="-97 97">
        <lane id=":77_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="520.06,833.59 525.10,837.54" outlineShape="521.29,832.02 526.33,835.97 525.85,837.09 525.91,838.52 526.43,840.00 523.86,839.12 518.83,835.17"/>
    </edge>
    <edge id=":77_c2" function="crossing" crossingEdges="98 -98">
        <lane id=":77_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="519.84,852.66 511.38,848.13" outlineShape="518.90,854.42 510.44,849.89 512.29,846.35 520.79,850.90 522.38,852.23 521.43,852.11 520.54,852.44 519.69,853.21"/>
    </edge>
    <edge id=":77_w0" function="walkingarea">
        <lane id=":77_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="518.90,854.42 520.66,855.37 522.93,855.10 524.43,853.78 523.38,852.78 522.38,852.23 521.43,852.11 520.54,852.44 519.69,853.21"/>
    </edge>
    <edge id=":77_w1" function="walkingarea">
        <lane id=":77_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.91" width="4.00" shape="531.63,847.44 533.13,846.11 527.90,837.20 526.33,835.97 525.85,837.09 525.91,838.52 526.53,840.28 527.68,842.35 529.38,844.73"/>
    </edge>
    <edge id=":77_w2" function="walkingarea">
        <lane id=":77_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.42" width="4.00" shape="521.29,832.02 519.72,830.79 517.09,834.25 515.16,837.03 513.65,839.51 512.26,842.07 510.70,845.09 508.67,848.95 510.44,849.89 512.50,845.94 514.01,842.99 515.29,840.59 516.71,838.26 518.59,835.56"/>
    </edge>
    <edge id=":81_0" function="internal">
        <lane id=":81_0_0" index="0" disallow="pedestrian" speed="12.79" length="15.29" shape="468.70,970.61 462.99,965.51 458.37,961.97 456.79,961.09"/>
    </edge>
    <edge id=":81_1" function="internal">
        <lane id=":81_1_0" index="0" disallow="pedestrian" speed="13.73" length="30.96" shape="468.70,970.61 463.21,963.67 460.72,956.02 461.24,947.67 463.31,942.36"/>
    </edge>
    <edge id=":81_2" function="internal">
        <lane id=":81_2_0" index="0" disallow="pedestrian" speed="9.00" length="7.46" shape="468.70,970.61 464.75,964.62 464.76,964.34"/>
    </edge>
    <edge id=":81_13" function="internal">
        <lane id=":81_13_0" index="0" disallow="pedestrian" speed="12.79" length="4.69" shape="456.79,961.09 454.85,960.00 452.41,959.60"/>
    </edge>
    <edge id=":81_14" function="internal">
        <lane id=":81_14_0" index="0" disallow="pedestrian" speed="13.73" length="4.03" shape="463.31,942.36 464.78,938.61"/>
    </edge>
    <edge id=":81_15" function="internal">
        <lane id=":81_15_0" index="0" disallow="pedestrian" speed="9.00" length="19.18" shape="464.76,964.34 465.03,958.92 468.98,954.24 476.03,951.32"/>
    </edge>
    <edge id=":81_3" function="internal">
        <lane id=":81_3_0" index="0" disallow="pedestrian" speed="6.51" length="2.87" shape="477.38,957.57 474.65,958.46"/>
    </edge>
    <edge id=":81_4" function="internal">
        <lane id=":81_4_0" index="0" disallow="pedestrian" speed="13.89" length="25.10" shape="477.38,957.57 469.69,958.72 463.98,958.84 458.73,958.82 452.41,959.60"/>
    </edge>
    <edge id=":81_5" function="internal">
        <lane id=":81_5_0" index="0" disallow="pedestrian" speed="8.68" length="3.21" shape="476.71,954.44 473.50,954.39"/>
    </edge>
    <edge id=":81_16" function="internal">
        <lane id=":81_16_0" index="0" disallow="pedestrian" speed="6.51" length="10.35" shape="474.65,958.46 473.08,958.96 470.94,960.82 470.94,963.15 473.09,965.95"/>
    </edge>
    <edge id=":81_17" function="internal">
        <lane id=":81_17_0" index="0" disallow="pedestrian" speed="8.68" length="22.72" shape="473.50,954.39 469.57,954.31 464.75,951.04 462.93,945.50 464.78,938.61"/>
    </edge>
    <edge id=":81_6" function="internal">
        <lane id=":81_6_0" index="0" disallow="pedestrian" speed="6.21" length="8.42" shape="470.42,941.63 469.00,945.27 469.35,947.57 471.33,948.48"/>
    </edge>
    <edge id=":81_7" function="internal">
        <lane id=":81_7_0" index="0" disallow="pedestrian" speed="12.48" length="24.70" shape="470.42,941.63 466.95,949.83 465.87,957.01 467.19,963.16 468.51,964.98"/>
    </edge>
    <edge id=":81_8" function="internal">
        <lane id=":81_8_0" index="0" disallow="pedestrian" speed="13.89" length="4.67" shape="467.60,940.12 465.28,944.17"/>
    </edge>
    <edge id=":81_18" function="internal">
        <lane id=":81_18_0" index="0" disallow="pedestrian" speed="6.21" length="4.06" shape="471.33,948.48 471.47,948.55 475.36,948.19"/>
    </edge>
    <edge id=":81_19" function="internal">
        <lane id=":81_19_0" index="0" disallow="pedestrian" speed="12.48" length="4.07" shape="468.51,964.98 470.89,968.28"/>
    </edge>
    <edge id=":81_20" function="internal">
        <lane id=":81_20_0" index="0" disallow="pedestrian" speed="13.89" length="20.43" shape="465.28,944.17 462.95,948.24 458.87,954.19 455.36,957.98 452.41,959.60"/>
    </edge>
    <edge id=":81_9" function="internal">
        <lane id=":81_9_0" index="0" disallow="pedestrian" speed="13.66" length="16.55" shape="451.16,953.32 454.42,951.92 457.78,949.00 461.23,944.56 462.73,942.05"/>
    </edge>
    <edge id=":81_10" function="internal">
        <lane id=":81_10_0" index="0" disallow="pedestrian" speed="13.89" length="24.76" shape="451.16,953.32 475.36,948.19"/>
        <lane id=":81_10_1" index="1" disallow="pedestrian" speed="13.89" length="24.76" shape="451.79,956.46 476.03,951.32"/>
    </edge>
    <edge id=":81_12" function="internal">
        <lane id=":81_12_0" index="0" disallow="pedestrian" speed="13.68" length="3.13" shape="451.79,956.46 454.89,956.78"/>
    </edge>
    <edge id=":81_21" function="internal">
        <lane id=":81_21_0" index="0" disallow="pedestrian" speed="13.66" length="4.00" shape="462.73,942.05 464.78,938.61"/>
    </edge>
    <edge id=":81_22" function="internal">
        <lane id=":81_22_0" index="0" disallow="pedestrian" speed="13.68" length="19.83" shape="454.89,956.78 455.01,956.79 459.26,958.87 464.56,962.70 470.89,968.28"/>
    </edge>
    <edge id=":81_c0" function="crossing" crossingEdges="110 -110">
        <lane id=":81_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="472.73,963.42 466.15,970.41" outlineShape="474.18,964.79 467.60,971.78 467.53,971.85 464.65,969.08 471.27,962.05 473.19,961.16 472.95,961.38 472.70,962.39 473.11,963.52"/>
    </edge>
    <edge id=":81_c1" function="crossing" crossingEdges="-82 82">
        <lane id=":81_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="473.07,947.04 475.76,959.56" outlineShape="475.03,946.62 477.72,959.14 475.46,959.76 473.91,960.49 473.80,959.98 471.12,947.46 470.90,945.45 471.14,946.23 471.93,946.74 473.22,946.87"/>
    </edge>
    <edge id=":81_c2" function="crossing" crossingEdges="-98 98">
        <lane id=":81_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="462.42,939.61 470.89,944.14" outlineShape="463.37,937.85 471.83,942.38 471.09,944.05 470.86,945.33 471.14,946.23 471.82,946.67 469.94,945.91 461.48,941.38 461.38,941.33"/>
    </edge>
    <edge id=":81_c3" function="crossing" crossingEdges="102 -102">
        <lane id=":81_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="454.69,960.77 452.81,951.36" outlineShape="452.73,961.16 450.85,951.75 450.83,951.65 450.85,951.75 452.78,951.05 454.55,949.85 457.18,963.03 455.70,962.08 453.96,961.29"/>
    </edge>
    <edge id=":81_w0" function="walkingarea">
        <lane id=":81_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.57" width="4.00" shape="452.73,961.16 453.12,963.13 466.23,973.23 467.60,971.78 463.88,968.37 460.66,965.62 457.93,963.52 455.70,962.08 453.96,961.29"/>
    </edge>
    <edge id=":81_w1" function="walkingarea">
        <lane id=":81_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.19" width="4.00" shape="474.18,964.79 475.55,963.33 478.14,961.09 477.72,959.14 475.46,959.76 473.87,960.51 472.95,961.38 472.70,962.39 473.11,963.52"/>
    </edge>
    <edge id=":81_w2" function="walkingarea">
        <lane id=":81_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="475.03,946.62 474.61,944.67 473.59,943.32 471.83,942.38 471.09,944.05 470.86,945.33 471.14,946.23 471.93,946.74 473.22,946.87"/>
    </edge>
    <edge id=":81_w3" function="walkingarea">
        <lane id=":81_w3_0" index="0" allow="pedestrian" speed="2.78" length="11.79" width="4.00" shape="463.37,937.85 461.60,936.91 450.46,949.79 450.85,951.75 452.78,951.05 454.77,949.70 456.82,947.71 458.94,945.07 461.12,941.78"/>
    </edge>
    <edge id=":83_0" function="internal">
        <lane id=":83_0_0" index="0" disallow="pedestrian" speed="8.52" length="19.71" shape="930.11,662.77 926.68,658.29 925.89,654.16 927.73,650.37 932.20,646.93"/>
    </edge>
    <edge id=":83_1" function="internal">
        <lane id=":83_1_0" index="0" disallow="pedestrian" speed="5.38" length="7.09" shape="935.35,652.50 933.73,653.74 933.07,655.10 933.36,656.59 934.59,658.21"/>
        <lane id=":83_1_1" index="1" disallow="pedestrian" speed="7.12" length="9.32" shape="933.77,649.72 930.73,652.05 929.48,654.63 929.97,657.20"/>
    </edge>
    <edge id=":83_3" function="internal">
        <lane id=":83_3_0" index="0" disallow="pedestrian" speed="7.12" length="4.08" shape="929.97,657.20 930.02,657.44 932.35,660.49"/>
    </edge>
    <edge id=":83_c0" function="crossing" crossingEdges="-84 84">
        <lane id=":83_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="934.29,655.66 927.56,662.52" outlineShape="935.71,657.07 928.99,663.92 925.46,661.80 925.56,662.23 927.59,665.34 928.92,663.99 926.13,661.11 932.86,654.26 935.48,654.35 935.06,654.83 934.87,655.34 934.92,655.89 935.20,656.46"/>
    </edge>
    <edge id=":83_w0" function="walkingarea">
        <lane id=":83_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.51" width="4.00" shape="931.41,645.53 930.43,643.79 927.67,646.27 925.74,649.84 924.70,654.00 924.62,658.29 925.56,662.23 927.59,665.34 928.99,663.92 926.00,660.41 924.37,657.07 924.09,653.92 925.17,650.95 927.62,648.15"/>
    </edge>
    <edge id=":83_w1" function="walkingarea">
        <lane id=":83_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.11" width="4.00" shape="935.71,657.07 937.11,655.64 936.13,653.90 935.48,654.35 935.06,654.83 934.87,655.34 934.92,655.89 935.20,656.46"/>
    </edge>
    <edge id=":85_0" function="internal">
        <lane id=":85_0_0" index="0" disallow="pedestrian" speed="13.89" length="17.22" shape="1111.31,836.74 1110.13,832.09 1108.99,828.90 1107.08,826.21 1103.60,823.01"/>
        <lane id=":85_0_1" index="1" disallow="pedestrian" speed="13.89" length="17.22" shape="1114.41,835.94 1113.06,830.72 1111.75,827.15 1109.57,824.14 1105.64,820.55"/>
    </edge>
    <edge id=":85_2" function="internal">
        <lane id=":85_2_0" index="0" disallow="pedestrian" speed="13.89" length="25.35" shape="1114.41,835.94 1113.14,827.04 1114.14,820.20 1116.67,814.27 1118.09,811.63"/>
    </edge>
    <edge id=":85_3" function="internal">
        <lane id=":85_3_0" index="0" disallow="pedestrian" speed="10.11" length="5.94" shape="1114.41,835.94 1114.21,830.29 1114.36,830.04"/>
    </edge>
    <edge id=":85_14" function="internal">
        <lane id=":85_14_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="1118.09,811.63 1119.98,808.11"/>
    </edge>
    <edge id=":85_15" function="internal">
        <lane id=":85_15_0" index="0" disallow="pedestrian" speed="10.11" length="19.71" shape="1114.36,830.04 1116.87,825.91 1122.38,822.82 1130.74,821.00"/>
    </edge>
    <edge id=":85_4" function="internal">
        <lane id=":85_4_0" index="0" disallow="pedestrian" speed="8.48" length="11.82" shape="1131.51,827.35 1124.81,828.54 1120.24,830.24 1120.14,830.33"/>
    </edge>
    <edge id=":85_5" function="internal">
        <lane id=":85_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.19" shape="1131.51,827.35 1122.33,827.98 1117.35,827.64"/>
        <lane id=":85_5_1" index="1" disallow="pedestrian" speed="13.89" length="15.03" shape="1131.12,824.17 1122.61,824.78 1116.13,824.42"/>
    </edge>
    <edge id=":85_7" function="internal">
        <lane id=":85_7_0" index="0" disallow="pedestrian" speed="8.78" length="4.40" shape="1131.12,824.17 1126.74,823.79"/>
    </edge>
    <edge id=":85_16" function="internal">
        <lane id=":85_16_0" index="0" disallow="pedestrian" speed="8.48" length="5.86" shape="1120.14,830.33 1117.81,832.44 1117.51,835.14"/>
    </edge>
    <edge id=":85_17" function="internal">
        <lane id=":85_17_0" index="0" disallow="pedestrian" speed="13.89" length="14.73" shape="1117.35,827.64 1114.62,827.46 1108.38,825.81 1103.60,823.01"/>
        <lane id=":85_17_1" index="1" disallow="pedestrian" speed="13.89" length="11.30" shape="1116.13,824.42 1115.53,824.38 1109.87,822.97 1105.64,820.55"/>
    </edge>
    <edge id=":85_18" function="internal">
        <lane id=":85_18_0" index="0" disallow="pedestrian" speed="8.78" length="20.82" shape="1126.74,823.79 1124.13,823.57 1119.64,820.25 1118.10,814.87 1119.98,808.11"/>
    </edge>
    <edge id=":85_8" function="internal">
        <lane id=":85_8_0" index="0" disallow="pedestrian" speed="6.18" length="7.56" shape="1125.66,811.05 1124.44,814.41 1124.81,816.66 1126.29,817.51"/>
    </edge>
    <edge id=":85_9" function="internal">
        <lane id=":85_9_0" index="0" disallow="pedestrian" speed="13.89" length="26.25" shape="1125.66,811.05 1121.57,818.22 1118.46,823.70 1116.91,828.88 1117.51,835.14"/>
    </edge>
    <edge id=":85_10" function="internal">
        <lane id=":85_10_0" index="0" disallow="pedestrian" speed="9.45" length="8.58" shape="1122.82,809.58 1118.32,816.89"/>
    </edge>
    <edge id=":85_19" function="internal">
        <lane id=":85_19_0" index="0" disallow="pedestrian" speed="6.18" length="4.14" shape="1126.29,817.51 1126.78,817.79 1130.36,817.82"/>
    </edge>
    <edge id=":85_20" function="internal">
        <lane id=":85_20_0" index="0" disallow="pedestrian" speed="9.45" length="14.97" shape="1118.32,816.89 1113.95,821.15 1109.73,822.37 1105.64,820.55"/>
    </edge>
    <edge id=":85_11" function="internal">
        <lane id=":85_11_0" index="0" disallow="pedestrian" speed="8.28" length="13.75" shape="1107.69,818.09 1110.32,819.02 1113.25,817.66 1116.47,814.03 1117.94,811.55"/>
    </edge>
    <edge id=":85_12" function="internal">
        <lane id=":85_12_0" index="0" disallow="pedestrian" speed="13.89" length="19.74" shape="1107.69,818.09 1111.37,820.14 1116.44,821.30 1122.90,821.59 1126.75,821.30"/>
    </edge>
    <edge id=":85_13" function="internal">
        <lane id=":85_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.25" shape="1107.69,818.09 1112.07,822.07 1114.51,825.40 1116.00,829.34 1117.51,835.14"/>
    </edge>
    <edge id=":85_21" function="internal">
        <lane id=":85_21_0" index="0" disallow="pedestrian" speed="8.28" length="4.01" shape="1117.94,811.55 1119.98,808.11"/>
    </edge>
    <edge id=":85_22" function="internal">
        <lane id=":85_22_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" shape="1126.75,821.30 1130.74,821.00"/>
    </edge>
    <edge id=":85_c0" function="crossing" crossingEdges="262 -262">
        <lane id=":85_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1118.56,832.81 1109.26,835.20" outlineShape="1119.15,834.72 1109.66,837.16 1108.98,834.03 1108.77,833.26 1118.06,830.87 1120.83,831.74 1119.99,832.25 1119.11,833.43"/>
    </edge>
    <edge id=":85_c1" function="crossing" crossingEdges="425 -425">
        <lane id=":85_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1128.18,816.47 1129.71,829.18" outlineShape="1130.17,816.23 1131.70,828.94 1127.74,829.53 1127.73,829.42 1126.19,816.71 1126.26,814.63 1126.52,815.47 1127.27,816.05 1128.49,816.30"/>
    </edge>
    <edge id=":85_c2" function="crossing" crossingEdges="-378 378">
        <lane id=":85_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1117.64,809.15 1126.17,813.57" outlineShape="1118.56,807.37 1127.09,811.79 1126.43,813.34 1126.24,814.57 1126.52,815.47 1127.22,816.01 1125.24,815.34 1116.72,810.92 1116.62,810.87"/>
    </edge>
    <edge id=":85_c3" function="crossing" crossingEdges="-86 86">
        <lane id=":85_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="1104.11,825.52 1110.25,818.14" outlineShape="1102.51,824.32 1108.77,816.78 1109.94,817.39 1111.34,817.08 1112.07,816.54 1111.79,819.42 1105.65,826.80 1105.51,826.96 1104.95,826.34"/>
    </edge>
    <edge id=":85_w0" function="walkingarea">
        <lane id=":85_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.15" width="4.00" shape="1102.57,824.24 1101.29,825.78 1107.82,837.64 1109.76,837.14 1108.98,834.03 1108.34,831.67 1107.60,829.78 1106.55,828.10 1104.95,826.34"/>
    </edge>
    <edge id=":85_w1" function="walkingarea">
        <lane id=":85_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="1119.06,834.74 1120.99,834.24 1131.94,830.93 1131.70,828.94 1127.54,829.56 1124.20,830.32 1121.68,831.22 1119.99,832.25 1119.11,833.43"/>
    </edge>
    <edge id=":85_w2" function="walkingarea">
        <lane id=":85_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="1130.17,816.23 1129.93,814.25 1128.86,812.71 1127.09,811.79 1126.43,813.34 1126.24,814.57 1126.52,815.47 1127.27,816.05 1128.49,816.30"/>
    </edge>
    <edge id=":85_w3" function="walkingarea">
        <lane id=":85_w3_0" index="0" allow="pedestrian" speed="2.78" length="8.80" width="4.00" shape="1118.56,807.37 1116.79,806.45 1109.99,815.32 1108.71,816.86 1109.94,817.39 1111.34,817.08 1112.90,815.92 1114.62,813.92 1116.51,811.07"/>
    </edge>
    <edge id=":87_0" function="internal">
        <lane id=":87_0_0" index="0" disallow="pedestrian" speed="13.89" length="18.88" shape="944.19,889.87 941.90,894.99 940.26,898.46 938.38,901.80 935.41,906.55"/>
    </edge>
    <edge id=":87_1" function="internal">
        <lane id=":87_1_0" index="0" disallow="pedestrian" speed="9.15" length="4.88" shape="944.19,889.87 941.57,893.99"/>
    </edge>
    <edge id=":87_6" function="internal">
        <lane id=":87_6_0" index="0" disallow="pedestrian" speed="9.15" length="14.94" shape="941.57,893.99 941.26,894.48 937.58,896.93 933.16,897.22 927.98,895.36"/>
    </edge>
    <edge id=":87_2" function="internal">
        <lane id=":87_2_0" index="0" disallow="pedestrian" speed="7.19" length="7.16" shape="930.98,889.70 934.59,891.20 937.50,891.51 937.81,891.39"/>
    </edge>
    <edge id=":87_3" function="internal">
        <lane id=":87_3_0" index="0" disallow="pedestrian" speed="8.60" length="13.51" shape="929.48,892.53 934.02,895.62 936.52,898.98 936.99,902.63 936.93,902.77"/>
    </edge>
    <edge id=":87_7" function="internal">
        <lane id=":87_7_0" index="0" disallow="pedestrian" speed="7.19" length="4.65" shape="937.81,891.39 939.73,890.63 941.27,888.56"/>
    </edge>
    <edge id=":87_8" function="internal">
        <lane id=":87_8_0" index="0" disallow="pedestrian" speed="8.60" length="4.07" shape="936.93,902.77 935.41,906.55"/>
    </edge>
    <edge id=":87_4" function="internal">
        <lane id=":87_4_0" index="0" disallow="pedestrian" speed="6.42" length="5.02" shape="930.02,903.10 931.08,900.75 931.10,898.68 930.92,898.36"/>
    </edge>
    <edge id=":87_5" function="internal">
        <lane id=":87_5_0" index="0" disallow="pedestrian" speed="13.89" length="18.41" shape="932.71,904.82 935.61,900.20 937.44,896.93 939.04,893.55 941.27,888.56"/>
    </edge>
    <edge id=":87_9" function="internal">
        <lane id=":87_9_0" index="0" disallow="pedestrian" speed="6.42" length="4.29" shape="930.92,898.36 930.07,896.88 927.98,895.36"/>
    </edge>
    <edge id=":87_c0" function="crossing" crossingEdges="-88 88">
        <lane id=":87_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="938.99,889.73 944.83,892.35" outlineShape="939.81,887.90 945.65,890.53 944.02,894.18 938.17,891.55 936.43,889.84 936.94,889.89 938.16,889.62 939.12,888.96"/>
    </edge>
    <edge id=":87_c1" function="crossing" crossingEdges="-96 96">
        <lane id=":87_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="929.00,897.71 933.50,889.23" outlineShape="927.23,896.77 931.73,888.29 931.78,888.20 931.73,888.29 933.73,889.22 935.47,889.75 935.27,890.17 930.77,898.65 929.45,900.32 929.51,900.07 929.43,899.11 929.03,898.25 928.30,897.47"/>
    </edge>
    <edge id=":87_c2" function="crossing" crossingEdges="264 -264">
        <lane id=":87_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="937.84,905.73 929.75,900.55" outlineShape="936.76,907.41 928.67,902.24 928.59,902.18 928.67,902.24 929.25,901.11 929.51,900.07 929.43,899.11 929.03,898.25 928.85,898.06 930.83,898.87 938.91,904.04 936.76,907.41 938.44,908.49 940.58,905.11"/>
    </edge>
    <edge id=":87_w0" function="walkingarea">
        <lane id=":87_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.19" width="4.00" shape="936.76,907.41 938.44,908.49 940.65,905.00 942.22,902.38 943.43,900.17 944.53,897.90 945.79,895.12 947.47,891.35 945.65,890.53 943.99,894.24 942.75,896.99 941.66,899.22 940.48,901.40 938.93,903.97"/>
    </edge>
    <edge id=":87_w1" function="walkingarea">
        <lane id=":87_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.92" width="4.00" shape="939.81,887.90 937.99,887.08 932.67,886.52 931.73,888.29 933.73,889.22 935.47,889.75 936.94,889.89 938.16,889.62 939.12,888.96"/>
    </edge>
    <edge id=":87_w2" function="walkingarea">
        <lane id=":87_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="927.23,896.77 926.30,898.54 926.99,901.16 928.67,902.24 929.25,901.11 929.51,900.07 929.43,899.11 929.03,898.25 928.30,897.47"/>
    </edge>
    <edge id=":92_0" function="internal">
        <lane id=":92_0_0" index="0" disallow="pedestrian" speed="6.81" length="7.89" shape="339.72,450.01 337.17,446.64 334.71,445.01 334.00,445.04"/>
    </edge>
    <edge id=":92_1" function="internal">
        <lane id=":92_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.85" shape="339.72,450.01 335.97,444.05 333.63,439.70 332.42,435.04 332.08,428.11"/>
        <lane id=":92_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.85" shape="342.45,448.34 338.97,442.83 336.76,438.82 335.61,434.51 335.28,428.11"/>
    </edge>
    <edge id=":92_3" function="internal">
        <lane id=":92_3_0" index="0" disallow="pedestrian" speed="8.47" length="5.21" shape="342.45,448.34 340.27,443.60"/>
    </edge>
    <edge id=":92_13" function="internal">
        <lane id=":92_13_0" index="0" disallow="pedestrian" speed="6.81" length="4.61" shape="334.00,445.04 332.33,445.11 330.04,446.96"/>
    </edge>
    <edge id=":92_14" function="internal">
        <lane id=":92_14_0" index="0" disallow="pedestrian" speed="8.47" length="15.68" shape="340.27,443.60 339.70,442.36 339.66,437.79 342.30,434.64 347.65,432.89"/>
    </edge>
    <edge id=":92_4" function="internal">
        <lane id=":92_4_0" index="0" disallow="pedestrian" speed="6.20" length="6.32" shape="348.63,439.22 345.67,440.11 344.11,441.65 344.03,442.68"/>
    </edge>
    <edge id=":92_5" function="internal">
        <lane id=":92_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.95" shape="348.63,439.22 342.43,439.99 338.00,440.78 334.24,442.71 330.04,446.96"/>
    </edge>
    <edge id=":92_6" function="internal">
        <lane id=":92_6_0" index="0" disallow="pedestrian" speed="8.44" length="4.02" shape="348.14,436.05 344.12,436.23"/>
    </edge>
    <edge id=":92_15" function="internal">
        <lane id=":92_15_0" index="0" disallow="pedestrian" speed="6.20" length="4.25" shape="344.03,442.68 343.94,443.83 345.18,446.67"/>
    </edge>
    <edge id=":92_16" function="internal">
        <lane id=":92_16_0" index="0" disallow="pedestrian" speed="8.44" length="13.76" shape="344.12,436.23 342.51,436.31 338.49,435.07 336.08,432.33 335.28,428.11"/>
    </edge>
    <edge id=":92_7" function="internal">
        <lane id=":92_7_0" index="0" disallow="pedestrian" speed="7.05" length="8.04" shape="338.48,428.11 339.05,430.74 340.77,432.41 343.64,433.13"/>
    </edge>
    <edge id=":92_8" function="internal">
        <lane id=":92_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.19" shape="338.48,428.11 338.80,433.99 339.90,437.93 341.96,441.61 345.18,446.67"/>
    </edge>
    <edge id=":92_9" function="internal">
        <lane id=":92_9_0" index="0" disallow="pedestrian" speed="13.89" length="5.81" shape="338.48,428.11 338.08,433.91"/>
    </edge>
    <edge id=":92_17" function="internal">
        <lane id=":92_17_0" index="0" disallow="pedestrian" speed="7.05" length="4.02" shape="343.64,433.13 347.65,432.89"/>
    </edge>
    <edge id=":92_18" function="internal">
        <lane id=":92_18_0" index="0" disallow="pedestrian" speed="13.89" length="15.54" shape="338.08,433.91 338.06,434.19 336.65,438.39 334.05,442.17 330.04,446.96"/>
    </edge>
    <edge id=":92_10" function="internal">
        <lane id=":92_10_0" index="0" disallow="pedestrian" speed="13.89" length="18.03" shape="327.58,444.92 330.62,440.69 331.91,437.26 332.16,433.47 332.08,428.11"/>
    </edge>
    <edge id=":92_11" function="internal">
        <lane id=":92_11_0" index="0" disallow="pedestrian" speed="13.89" length="20.09" shape="327.58,444.92 332.01,440.00 336.30,436.59 341.24,434.33 343.74,433.77"/>
    </edge>
    <edge id=":92_12" function="internal">
        <lane id=":92_12_0" index="0" disallow="pedestrian" speed="8.88" length="6.73" shape="327.58,444.92 332.24,440.72 332.69,440.61"/>
    </edge>
    <edge id=":92_19" function="internal">
        <lane id=":92_19_0" index="0" disallow="pedestrian" speed="13.89" length="4.01" shape="343.74,433.77 347.65,432.89"/>
    </edge>
    <edge id=":92_20" function="internal">
        <lane id=":92_20_0" index="0" disallow="pedestrian" speed="8.88" length="15.46" shape="332.69,440.61 336.73,439.61 341.04,441.59 345.18,446.67"/>
    </edge>
    <edge id=":92_c0" function="crossing" crossingEdges="-93 93">
        <lane id=":92_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="345.50,444.12 337.31,449.14" outlineShape="346.54,445.83 338.36,450.84 338.27,450.90 338.36,450.84 337.04,448.94 335.86,447.69 336.27,447.43 344.45,442.42 346.42,441.70 345.82,442.44 345.64,443.37 345.88,444.51"/>
    </edge>
    <edge id=":92_c1" function="crossing" crossingEdges="226 -226">
        <lane id=":92_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="345.43,431.62 346.90,441.10" outlineShape="347.40,431.31 348.87,440.80 347.44,441.15 346.42,441.70 345.82,442.44 345.64,443.37 344.92,441.41 343.45,431.92 343.38,431.46 345.17,431.54"/>
    </edge>
    <edge id=":92_c2" function="crossing" crossingEdges="232 -232">
        <lane id=":92_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="330.48,430.11 340.08,430.11" outlineShape="330.48,428.11 340.08,428.11 340.28,429.40 340.89,430.39 341.91,431.08 342.33,431.19 340.08,432.11 330.48,432.11 330.53,431.68"/>
    </edge>
    <edge id=":92_c3" function="crossing" crossingEdges="230 -230">
        <lane id=":92_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="332.55,446.44 327.62,442.36" outlineShape="331.28,447.98 326.34,443.90 326.27,443.83 328.46,441.11 328.71,440.66 328.89,440.82 333.83,444.89 334.84,447.01 334.58,446.84 333.42,446.65 332.32,447.03"/>
    </edge>
    <edge id=":92_w0" function="walkingarea">
        <lane id=":92_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.72" width="4.00" shape="331.28,447.98 332.82,449.25 336.65,451.89 338.36,450.84 337.04,448.94 335.78,447.61 334.58,446.84 333.42,446.65 332.32,447.03"/>
    </edge>
    <edge id=":92_w1" function="walkingarea">
        <lane id=":92_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="346.54,445.83 348.25,444.79 349.18,442.77 348.87,440.80 347.44,441.15 346.42,441.70 345.82,442.44 345.64,443.37 345.88,444.51"/>
    </edge>
    <edge id=":92_w2" function="walkingarea">
        <lane id=":92_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.89" width="4.00" shape="347.40,431.31 347.10,429.33 342.08,428.11 340.08,428.11 340.28,429.40 340.89,430.39 341.91,431.08 343.34,431.46 345.17,431.54"/>
    </edge>
    <edge id=":92_w3" function="walkingarea">
        <lane id=":92_w3_0" index="0" allow="pedestrian" speed="2.78" length="10.18" width="4.00" shape="330.48,428.11 328.48,428.11 324.80,442.62 326.34,443.90 328.46,441.11 329.73,438.82 330.36,436.71 330.56,434.43 330.53,431.68"/>
    </edge>

    <edge id="-102" from="101" to="81" priority="-1">
        <lane id="-102_0" index="0" allow="pedestrian" speed="13.89" length="187.36" width="2.00" shape="266.92,987.43 450.65,950.77"/>
        <lane id="-102_1" index="1" disallow="pedestrian" speed="13.89" length="187.36" shape="267.43,989.98 451.16,953.32"/>
        <lane id="-102_2" index="2" disallow="pedestrian" speed="13.89" length="187.36" shape="268.05,993.12 451.79,956.46"/>
    </edge>
    <edge id="-11" from="10" to="1" priority="-1">
        <lane id="-11_0" index="0" allow="pedestrian" speed="13.89" length="120.44" width="2.00" shape="689.04,795.48 724.48,680.38"/>
        <lane id="-11_1" index="1" disallow="pedestrian" speed="13.89" length="120.44" shape="691.53,796.25 726.97,681.14"/>
        <lane id="-11_2" index="2" disallow="pedestrian" speed="13.89" length="120.44" shape="694.59,797.19 730.03,682.09"/>
    </edge>
    <edge id="-110" from="109" to="81" priority="-1">
        <lane id="-110_0" index="0" allow="pedestrian" speed="13.89" length="185.02" width="2.00" shape="601.64,1099.33 466.92,972.51"/>
        <lane id="-110_1" index="1" disallow="pedestrian" speed="13.89" length="185.02" shape="603.42,1097.43 468.70,970.61"/>
    </edge>
    <edge id="-116" from="115" to="83" priority="-1">
        <lane id="-116_0" index="0" allow="pedestrian" speed="13.89" length="124.48" width="2.00" shape="1045.03,593.60 936.62,654.77"/>
        <lane id="-116_1" index="1" disallow="pedestrian" speed="13.89" length="124.48" shape="1043.75,591.33 935.35,652.50"/>
        <lane id="-116_2" index="2" disallow="pedestrian" speed="13.89" length="124.48" shape="1042.18,588.54 933.77,649.72"/>
    </edge>
    <edge id="-21" from="20" to="1" priority="-1">
        <lane id="-21_0" index="0" allow="pedestrian" speed="13.89" length="172.78" width="2.00" shape="898.27,758.19 742.42,683.61"/>
        <lane id="-21_1" index="1" disallow="pedestrian" speed="13.89" length="172.78" shape="899.40,755.84 743.54,681.26"/>
        <lane id="-21_2" index="2" disallow="pedestrian" speed="13.89" length="172.78" shape="900.78,752.96 744.92,678.38"/>
    </edge>
    <edge id="-223" from="222" to="24" priority="-1">
        <lane id="-223_0" index="0" allow="pedestrian" speed="13.89" length="126.72" width="2.00" shape="652.26,328.66 674.39,453.43"/>
        <lane id="-223_1" index="1" disallow="pedestrian" speed="13.89" length="126.72" shape="649.70,329.11 671.83,453.89"/>
        <lane id="-223_2" index="2" disallow="pedestrian" speed="13.89" length="126.72" shape="646.55,329.67 668.68,454.44"/>
    </edge>
    <edge id="-226" from="225" to="92" priority="-1">
        <lane id="-226_0" index="0" allow="pedestrian" speed="13.89" length="116.56" width="2.00" shape="464.21,423.94 349.03,441.79"/>
        <lane id="-226_1" index="1" disallow="pedestrian" speed="13.89" length="116.56" shape="463.81,421.37 348.63,439.22"/>
        <lane id="-226_2" index="2" disallow="pedestrian" speed="13.89" length="116.56" shape="463.32,418.20 348.14,436.05"/>
    </edge>
    <edge id="-23" from="22" to="2" priority="-1">
        <lane id="-23_0" index="0" allow="pedestrian" speed="13.89" length="70.20" width="2.00" shape="555.37,510.28 597.29,566.59"/>
        <lane id="-23_1" index="1" disallow="pedestrian" speed="13.89" length="70.20" shape="553.29,511.83 595.20,568.14"/>
        <lane id="-23_2" index="2" disallow="pedestrian" speed="13.89" length="70.20" shape="550.72,513.74 592.64,570.05"/>
    </edge>
    <edge id="-230" from="229" to="92" priority="-1">
        <lane id="-230_0" index="0" allow="pedestrian" speed="13.89" length="169.32" width="2.00" shape="217.67,573.74 325.57,443.26"/>
        <lane id="-230_1" index="1" disallow="pedestrian" speed="13.89" length="169.32" shape="219.67,575.39 327.58,444.92"/>
    </edge>
    <edge id="-232" from="231" to="92" priority="-1">
        <lane id="-232_0" index="0" allow="pedestrian" speed="13.89" length="169.33" width="2.00" shape="341.08,258.78 341.08,428.11"/>
        <lane id="-232_1" index="1" disallow="pedestrian" speed="13.89" length="169.33" shape="338.48,258.78 338.48,428.11"/>
    </edge>
    <edge id="-234" from="109" to="45" priority="-1">
        <lane id="-234_0" index="0" allow="pedestrian" speed="13.89" length="162.20" width="2.00" shape="618.11,1094.63 713.68,963.57"/>
        <lane id="-234_1" index="1" disallow="pedestrian" speed="13.89" length="162.20" shape="620.21,1096.16 715.78,965.10"/>
    </edge>
    <edge id="-236" from="235" to="45" priority="-1">
        <lane id="-236_0" index="0" allow="pedestrian" speed="13.89" length="139.38" width="2.00" shape="858.27,1010.78 726.93,964.12"/>
        <lane id="-236_1" index="1" disallow="pedestrian" speed="13.89" length="139.38" shape="859.14,1008.33 727.81,961.67"/>
    </edge>
    <edge id="-238" from="237" to="101" priority="-1">
        <lane id="-238_0" index="0" allow="pedestrian" speed="13.89" length="99.23" width="2.00" shape="296.04,1097.71 253.51,1008.06"/>
        <lane id="-238_1" index="1" disallow="pedestrian" speed="13.89" length="99.23" shape="298.39,1096.60 255.86,1006.95"/>
        <lane id="-238_2" index="2" disallow="pedestrian" speed="13.89" length="99.23" shape="301.28,1095.23 258.75,1005.58"/>
    </edge>
    <edge id="-240" from="239" to="101" priority="-1">
        <lane id="-240_0" index="0" allow="pedestrian" speed="13.89" length="98.14" width="2.00" shape="290.94,890.18 264.34,984.65"/>
        <lane id="-240_1" index="1" disallow="pedestrian" speed="13.89" length="98.14" shape="288.44,889.47 261.84,983.94"/>
    </edge>
    <edge id="-246" from="245" to="101" priority="-1">
        <lane id="-246_0" index="0" allow="pedestrian" speed="13.89" length="159.76" width="2.00" shape="120.96,893.88 252.16,985.05"/>
        <lane id="-246_1" index="1" disallow="pedestrian" speed="13.89" length="159.76" shape="119.48,896.02 250.67,987.18"/>
        <lane id="-246_2" index="2" disallow="pedestrian" speed="13.89" length="159.76" shape="117.65,898.64 248.85,989.81"/>
    </edge>
    <edge id="-248" from="247" to="109" priority="-1">
        <lane id="-248_0" index="0" allow="pedestrian" speed="13.89" length="170.48" width="2.00" shape="698.43,1261.11 611.36,1114.54"/>
        <lane id="-248_1" index="1" disallow="pedestrian" speed="13.89" length="170.48" shape="700.66,1259.78 613.60,1113.21"/>
        <lane id="-248_2" index="2" disallow="pedestrian" speed="13.89" length="170.48" shape="703.41,1258.15 616.35,1111.58"/>
    </edge>
    <edge id="-25" from="24" to="2" priority="-1">
        <lane id="-25_0" index="0" allow="pedestrian" speed="13.89" length="116.43" width="2.00" shape="668.98,471.02 611.22,572.11"/>
        <lane id="-25_1" index="1" disallow="pedestrian" speed="13.89" length="116.43" shape="666.73,469.73 608.96,570.82"/>
    </edge>
    <edge id="-250" from="249" to="115" priority="-1">
        <lane id="-250_0" index="0" allow="pedestrian" speed="13.89" length="154.55" width="2.00" shape="1201.83,637.74 1054.96,589.64"/>
        <lane id="-250_1" index="1" disallow="pedestrian" speed="13.89" length="154.55" shape="1202.64,635.26 1055.77,587.17"/>
    </edge>
    <edge id="-258" from="257" to="115" priority="-1">
        <lane id="-258_0" index="0" allow="pedestrian" speed="13.89" length="150.50" width="2.00" shape="1053.57,427.35 1052.77,577.85"/>
        <lane id="-258_1" index="1" disallow="pedestrian" speed="13.89" length="150.50" shape="1050.97,427.34 1050.17,577.84"/>
    </edge>
    <edge id="-262" from="261" to="85" priority="-1">
        <lane id="-262_0" index="0" allow="pedestrian" speed="13.89" length="96.31" width="2.00" shape="1132.83,930.65 1108.79,837.39"/>
        <lane id="-262_1" index="1" disallow="pedestrian" speed="13.89" length="96.31" shape="1135.35,930.00 1111.31,836.74"/>
        <lane id="-262_2" index="2" disallow="pedestrian" speed="13.89" length="96.31" shape="1138.45,929.20 1114.41,835.94"/>
    </edge>
    <edge id="-264" from="235" to="87" priority="-1">
        <lane id="-264_0" index="0" allow="pedestrian" speed="13.89" length="115.11" width="2.00" shape="865.80,998.66 927.83,901.70"/>
        <lane id="-264_1" index="1" disallow="pedestrian" speed="13.89" length="115.11" shape="867.99,1000.06 930.02,903.10"/>
        <lane id="-264_2" index="2" disallow="pedestrian" speed="13.89" length="115.11" shape="870.69,1001.79 932.71,904.82"/>
    </edge>
    <edge id="-265" from="225" to="222" priority="-1">
        <lane id="-265_0" index="0" allow="pedestrian" speed="13.89" length="174.24" width="2.00" shape="480.72,405.93 633.20,321.63"/>
        <lane id="-265_1" index="1" disallow="pedestrian" speed="13.89" length="174.24" shape="481.97,408.20 634.46,323.91"/>
    </edge>
    <edge id="-267" from="266" to="222" priority="-1">
        <lane id="-267_0" index="0" allow="pedestrian" speed="13.89" length="145.80" width="2.00" shape="640.82,169.56 650.39,315.04"/>
        <lane id="-267_1" index="1" disallow="pedestrian" speed="13.89" length="145.80" shape="638.23,169.73 647.79,315.21"/>
        <lane id="-267_2" index="2" disallow="pedestrian" speed="13.89" length="145.80" shape="635.04,169.94 644.60,315.42"/>
    </edge>
    <edge id="-276" from="275" to="225" priority="-1">
        <lane id="-276_0" index="0" allow="pedestrian" speed="13.89" length="195.83" width="2.00" shape="412.10,219.65 476.88,404.46"/>
        <lane id="-276_1" index="1" disallow="pedestrian" speed="13.89" length="195.83" shape="409.65,220.51 474.42,405.32"/>
        <lane id="-276_2" index="2" disallow="pedestrian" speed="13.89" length="195.83" shape="406.63,221.57 471.40,406.38"/>
    </edge>
    <edge id="-278" from="277" to="229" priority="-1">
        <lane id="-278_0" index="0" allow="pedestrian" speed="13.89" length="114.35" width="2.00" shape="124.79,493.18 209.29,570.23"/>
        <lane id="-278_1" index="1" disallow="pedestrian" speed="13.89" length="114.35" shape="123.04,495.10 207.54,572.15"/>
    </edge>
    <edge id="-284" from="283" to="229" priority="-1">
        <lane id="-284_0" index="0" allow="pedestrian" speed="13.89" length="125.51" width="2.00" shape="80.42,618.42 200.65,582.42"/>
        <lane id="-284_1" index="1" disallow="pedestrian" speed="13.89" length="125.51" shape="81.17,620.91 201.40,584.91"/>
    </edge>
    <edge id="-292" from="291" to="229" priority="-1">
        <lane id="-292_0" index="0" allow="pedestrian" speed="13.89" length="190.74" width="2.00" shape="194.85,785.72 210.80,595.65"/>
        <lane id="-292_1" index="1" disallow="pedestrian" speed="13.89" length="190.74" shape="197.44,785.93 213.39,595.87"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" allow="pedestrian" speed="13.89" length="143.82" width="2.00" shape="608.59,583.41 728.62,662.63"/>
        <lane id="-3_1" index="1" disallow="pedestrian" speed="13.89" length="143.82" shape="607.15,585.58 727.19,664.80"/>
    </edge>
    <edge id="-332" from="331" to="229" priority="-1">
        <lane id="-332_0" index="0" allow="pedestrian" speed="13.89" length="112.12" width="2.00" shape="298.10,677.96 222.43,595.24"/>
        <lane id="-332_1" index="1" disallow="pedestrian" speed="13.89" length="112.12" shape="300.02,676.21 224.34,593.49"/>
    </edge>
    <edge id="-334" from="333" to="231" priority="-1">
        <lane id="-334_0" index="0" allow="pedestrian" speed="13.89" length="165.87" width="2.00" shape="292.29,73.45 339.09,232.59"/>
        <lane id="-334_1" index="1" disallow="pedestrian" speed="13.89" length="165.87" shape="289.79,74.19 336.60,233.32"/>
        <lane id="-334_2" index="2" disallow="pedestrian" speed="13.89" length="165.87" shape="286.72,75.09 333.53,234.22"/>
    </edge>
    <edge id="-336" from="335" to="231" priority="-1">
        <lane id="-336_0" index="0" allow="pedestrian" speed="13.89" length="134.40" width="2.00" shape="202.14,184.48 325.34,238.18"/>
        <lane id="-336_1" index="1" disallow="pedestrian" speed="13.89" length="134.40" shape="201.10,186.86 324.30,240.56"/>
        <lane id="-336_2" index="2" disallow="pedestrian" speed="13.89" length="134.40" shape="199.82,189.79 323.02,243.49"/>
    </edge>
    <edge id="-337" from="257" to="43" priority="-1">
        <lane id="-337_0" index="0" allow="pedestrian" speed="13.89" length="186.01" width="2.00" shape="1038.93,424.39 853.18,434.11"/>
        <lane id="-337_1" index="1" disallow="pedestrian" speed="13.89" length="186.01" shape="1038.80,421.79 853.05,431.52"/>
        <lane id="-337_2" index="2" disallow="pedestrian" speed="13.89" length="186.01" shape="1038.63,418.60 852.88,428.32"/>
    </edge>
    <edge id="-340" from="339" to="235" priority="-1">
        <lane id="-340_0" index="0" allow="pedestrian" speed="13.89" length="105.74" width="2.00" shape="916.62,1107.06 862.77,1016.05"/>
        <lane id="-340_1" index="1" disallow="pedestrian" speed="13.89" length="105.74" shape="918.86,1105.73 865.01,1014.73"/>
        <lane id="-340_2" index="2" disallow="pedestrian" speed="13.89" length="105.74" shape="921.61,1104.10 867.76,1013.10"/>
    </edge>
    <edge id="-342" from="341" to="237" priority="-1">
        <lane id="-342_0" index="0" allow="pedestrian" speed="13.89" length="99.54" width="2.00" shape="234.94,1180.99 296.25,1102.57"/>
        <lane id="-342_1" index="1" disallow="pedestrian" speed="13.89" length="99.54" shape="236.99,1182.59 298.30,1104.17"/>
        <lane id="-342_2" index="2" disallow="pedestrian" speed="13.89" length="99.54" shape="239.51,1184.56 300.82,1106.14"/>
    </edge>
    <edge id="-344" from="343" to="237" priority="-1">
        <lane id="-344_0" index="0" allow="pedestrian" speed="13.89" length="203.98" width="2.00" shape="513.78,1146.35 313.53,1107.56"/>
        <lane id="-344_1" index="1" disallow="pedestrian" speed="13.89" length="203.98" shape="514.28,1143.80 314.02,1105.00"/>
    </edge>
    <edge id="-346" from="291" to="245" priority="-1">
        <lane id="-346_0" index="0" allow="pedestrian" speed="13.89" length="123.97" width="2.00" shape="202.21,796.57 120.45,889.76"/>
        <lane id="-346_1" index="1" disallow="pedestrian" speed="13.89" length="123.97" shape="200.26,794.85 118.50,888.04"/>
        <lane id="-346_2" index="2" disallow="pedestrian" speed="13.89" length="123.97" shape="197.85,792.74 116.09,885.93"/>
    </edge>
    <edge id="-349" from="348" to="247" priority="-1">
        <lane id="-349_0" index="0" allow="pedestrian" speed="13.89" length="195.09" width="2.00" shape="750.96,1475.06 711.34,1284.03"/>
        <lane id="-349_1" index="1" disallow="pedestrian" speed="13.89" length="195.09" shape="753.50,1474.53 713.89,1283.51"/>
    </edge>
    <edge id="-353" from="352" to="247" priority="-1">
        <lane id="-353_0" index="0" allow="pedestrian" speed="13.89" length="151.68" width="2.00" shape="870.96,1322.01 725.48,1279.12"/>
        <lane id="-353_1" index="1" disallow="pedestrian" speed="13.89" length="151.68" shape="871.70,1319.51 726.21,1276.63"/>
    </edge>
    <edge id="-377" from="376" to="247" priority="-1">
        <lane id="-377_0" index="0" allow="pedestrian" speed="13.89" length="197.45" width="2.00" shape="499.42,1274.03 696.64,1264.43"/>
        <lane id="-377_1" index="1" disallow="pedestrian" speed="13.89" length="197.45" shape="499.55,1276.63 696.77,1267.03"/>
        <lane id="-377_2" index="2" disallow="pedestrian" speed="13.89" length="197.45" shape="499.70,1279.82 696.92,1270.23"/>
    </edge>
    <edge id="-378" from="85" to="249" priority="-1">
        <lane id="-378_0" index="0" allow="pedestrian" speed="13.89" length="182.51" width="2.00" shape="1117.67,806.91 1201.66,644.87"/>
        <lane id="-378_1" index="1" disallow="pedestrian" speed="13.89" length="182.51" shape="1119.98,808.11 1203.97,646.07"/>
    </edge>
    <edge id="-382" from="381" to="249" priority="-1">
        <lane id="-382_0" index="0" allow="pedestrian" speed="13.89" length="172.41" width="2.00" shape="1342.03,509.88 1220.67,632.33"/>
        <lane id="-382_1" index="1" disallow="pedestrian" speed="13.89" length="172.41" shape="1340.19,508.05 1218.82,630.50"/>
    </edge>
    <edge id="-390" from="389" to="249" priority="-1">
        <lane id="-390_0" index="0" allow="pedestrian" speed="13.89" length="173.58" width="2.00" shape="1319.43,789.12 1215.76,649.90"/>
        <lane id="-390_1" index="1" disallow="pedestrian" speed="13.89" length="173.58" shape="1321.51,787.57 1217.85,648.35"/>
    </edge>
    <edge id="-392" from="391" to="257" priority="-1">
        <lane id="-392_0" index="0" allow="pedestrian" speed="13.89" length="205.62" width="2.00" shape="1266.80,403.36 1062.09,422.67"/>
        <lane id="-392_1" index="1" disallow="pedestrian" speed="13.89" length="205.62" shape="1266.55,400.77 1061.84,420.08"/>
        <lane id="-392_2" index="2" disallow="pedestrian" speed="13.89" length="205.62" shape="1266.25,397.58 1061.54,416.89"/>
    </edge>
    <edge id="-41" from="40" to="2" priority="-1">
        <lane id="-41_0" index="0" allow="pedestrian" speed="13.89" length="78.89" width="2.00" shape="520.80,625.22 588.62,584.91"/>
        <lane id="-41_1" index="1" disallow="pedestrian" speed="13.89" length="78.89" shape="522.13,627.45 589.95,587.15"/>
    </edge>
    <edge id="-416" from="415" to="257" priority="-1">
        <lane id="-416_0" index="0" allow="pedestrian" speed="13.89" length="133.40" width="2.00" shape="1079.29,276.45 1058.24,408.18"/>
        <lane id="-416_1" index="1" disallow="pedestrian" speed="13.89" length="133.40" shape="1076.72,276.04 1055.67,407.77"/>
        <lane id="-416_2" index="2" disallow="pedestrian" speed="13.89" length="133.40" shape="1073.56,275.53 1052.51,407.26"/>
    </edge>
    <edge id="-418" from="417" to="261" priority="-1">
        <lane id="-418_0" index="0" allow="pedestrian" speed="13.89" length="198.04" width="2.00" shape="1278.68,1099.21 1145.38,952.75"/>
        <lane id="-418_1" index="1" disallow="pedestrian" speed="13.89" length="198.04" shape="1280.60,1097.46 1147.30,951.00"/>
        <lane id="-418_2" index="2" disallow="pedestrian" speed="13.89" length="198.04" shape="1282.97,1095.31 1149.67,948.84"/>
    </edge>
    <edge id="-42" from="24" to="6" priority="-1">
        <lane id="-42_0" index="0" allow="pedestrian" speed="13.89" length="155.45" width="2.00" shape="677.95,463.07 817.83,530.87"/>
        <lane id="-42_1" index="1" disallow="pedestrian" speed="13.89" length="155.45" shape="676.82,465.41 816.70,533.21"/>
    </edge>
    <edge id="-424" from="423" to="261" priority="-1">
        <lane id="-424_0" index="0" allow="pedestrian" speed="13.89" length="175.89" width="2.00" shape="1071.61,1115.23 1130.76,949.59"/>
        <lane id="-424_1" index="1" disallow="pedestrian" speed="13.89" length="175.89" shape="1074.06,1116.11 1133.21,950.46"/>
        <lane id="-424_2" index="2" disallow="pedestrian" speed="13.89" length="175.89" shape="1077.07,1117.18 1136.22,951.54"/>
    </edge>
    <edge id="-425" from="389" to="85" priority="-1">
        <lane id="-425_0" index="0" allow="pedestrian" speed="13.89" length="189.27" width="2.00" shape="1319.73,807.25 1131.82,829.93"/>
        <lane id="-425_1" index="1" disallow="pedestrian" speed="13.89" length="189.27" shape="1319.42,804.67 1131.51,827.35"/>
        <lane id="-425_2" index="2" disallow="pedestrian" speed="13.89" length="189.27" shape="1319.03,801.49 1131.12,824.17"/>
    </edge>
    <edge id="-429" from="428" to="266" priority="-1">
        <lane id="-429_0" index="0" allow="pedestrian" speed="13.89" length="164.37" width="2.00" shape="552.53,-1.98 629.86,143.07"/>
        <lane id="-429_1" index="1" disallow="pedestrian" speed="13.89" length="164.37" shape="550.23,-0.75 627.56,144.30"/>
    </edge>
    <edge id="-431" from="430" to="266" priority="-1">
        <lane id="-431_0" index="0" allow="pedestrian" speed="13.89" length="111.15" width="2.00" shape="519.86,203.72 621.07,157.75"/>
        <lane id="-431_1" index="1" disallow="pedestrian" speed="13.89" length="111.15" shape="520.94,206.08 622.14,160.12"/>
    </edge>
    <edge id="-44" from="43" to="6" priority="-1">
        <lane id="-44_0" index="0" allow="pedestrian" speed="13.89" length="95.85" width="2.00" shape="850.52,436.52 835.99,531.27"/>
        <lane id="-44_1" index="1" disallow="pedestrian" speed="13.89" length="95.85" shape="847.95,436.13 833.42,530.87"/>
        <lane id="-44_2" index="2" disallow="pedestrian" speed="13.89" length="95.85" shape="844.79,435.64 830.25,530.39"/>
    </edge>
    <edge id="-447" from="446" to="266" priority="-1">
        <lane id="-447_0" index="0" allow="pedestrian" speed="13.89" length="168.78" width="2.00" shape="746.95,17.38 645.51,152.27"/>
        <lane id="-447_1" index="1" disallow="pedestrian" speed="13.89" length="168.78" shape="744.88,15.82 643.43,150.70"/>
        <lane id="-447_2" index="2" disallow="pedestrian" speed="13.89" length="168.78" shape="742.32,13.89 640.87,148.78"/>
    </edge>
    <edge id="-450" from="283" to="277" priority="-1">
        <lane id="-450_0" index="0" allow="pedestrian" speed="13.89" length="118.49" width="2.00" shape="66.79,612.37 102.20,499.29"/>
        <lane id="-450_1" index="1" disallow="pedestrian" speed="13.89" length="118.49" shape="69.27,613.14 104.68,500.07"/>
        <lane id="-450_2" index="2" disallow="pedestrian" speed="13.89" length="118.49" shape="72.33,614.10 107.73,501.02"/>
    </edge>
    <edge id="-452" from="451" to="277" priority="-1">
        <lane id="-452_0" index="0" allow="pedestrian" speed="13.89" length="100.79" width="2.00" shape="0.25,477.59 100.86,483.50"/>
        <lane id="-452_1" index="1" disallow="pedestrian" speed="13.89" length="100.79" shape="0.09,480.18 100.71,486.09"/>
    </edge>
    <edge id="-46" from="45" to="10" priority="-1">
        <lane id="-46_0" index="0" allow="pedestrian" speed="13.89" length="118.51" width="2.00" shape="712.34,944.62 687.61,828.71"/>
        <lane id="-46_1" index="1" disallow="pedestrian" speed="13.89" length="118.51" shape="714.88,944.07 690.16,828.17"/>
        <lane id="-46_2" index="2" disallow="pedestrian" speed="13.89" length="118.51" shape="718.01,943.41 693.29,827.50"/>
    </edge>
    <edge id="-48" from="47" to="10" priority="-1">
        <lane id="-48_0" index="0" allow="pedestrian" speed="13.89" length="94.58" width="2.00" shape="794.27,828.57 700.35,817.43"/>
        <lane id="-48_1" index="1" disallow="pedestrian" speed="13.89" length="94.58" shape="794.58,825.99 700.66,814.85"/>
    </edge>
    <edge id="-52" from="51" to="10" priority="-1">
        <lane id="-52_0" index="0" allow="pedestrian" speed="13.89" length="96.15" width="2.00" shape="614.00,732.05 685.35,796.50"/>
        <lane id="-52_1" index="1" disallow="pedestrian" speed="13.89" length="96.15" shape="612.26,733.98 683.60,798.43"/>
        <lane id="-52_2" index="2" disallow="pedestrian" speed="13.89" length="96.15" shape="610.11,736.35 681.46,800.81"/>
    </edge>
    <edge id="-56" from="55" to="10" priority="-1">
        <lane id="-56_0" index="0" allow="pedestrian" speed="13.89" length="117.85" width="2.00" shape="602.85,913.58 677.69,822.54"/>
        <lane id="-56_1" index="1" disallow="pedestrian" speed="13.89" length="117.85" shape="604.86,915.23 679.69,824.19"/>
    </edge>
    <edge id="-57" from="47" to="20" priority="-1">
        <lane id="-57_0" index="0" allow="pedestrian" speed="13.89" length="100.96" width="2.00" shape="811.16,812.60 898.42,761.83"/>
        <lane id="-57_1" index="1" disallow="pedestrian" speed="13.89" length="100.96" shape="812.46,814.85 899.73,764.07"/>
    </edge>
    <edge id="-61" from="60" to="20" priority="-1">
        <lane id="-61_0" index="0" allow="pedestrian" speed="13.89" length="78.93" width="2.00" shape="997.08,745.90 919.57,760.79"/>
        <lane id="-61_1" index="1" disallow="pedestrian" speed="13.89" length="78.93" shape="996.59,743.35 919.08,758.23"/>
    </edge>
    <edge id="-64" from="51" to="40" priority="-1">
        <lane id="-64_0" index="0" allow="pedestrian" speed="13.89" length="115.02" width="2.00" shape="593.89,733.21 514.34,650.12"/>
        <lane id="-64_1" index="1" disallow="pedestrian" speed="13.89" length="115.02" shape="595.77,731.41 516.22,648.33"/>
        <lane id="-64_2" index="2" disallow="pedestrian" speed="13.89" length="115.02" shape="598.08,729.20 518.53,646.11"/>
    </edge>
    <edge id="-65" from="22" to="40" priority="-1">
        <lane id="-65_0" index="0" allow="pedestrian" speed="13.89" length="103.95" width="2.00" shape="540.11,519.86 518.38,621.51"/>
        <lane id="-65_1" index="1" disallow="pedestrian" speed="13.89" length="103.95" shape="537.57,519.31 515.83,620.97"/>
    </edge>
    <edge id="-69" from="68" to="40" priority="-1">
        <lane id="-69_0" index="0" allow="pedestrian" speed="13.89" length="102.66" width="2.00" shape="423.47,556.00 503.45,620.36"/>
        <lane id="-69_1" index="1" disallow="pedestrian" speed="13.89" length="102.66" shape="421.84,558.03 501.82,622.38"/>
        <lane id="-69_2" index="2" disallow="pedestrian" speed="13.89" length="102.66" shape="419.84,560.52 499.82,624.88"/>
    </edge>
    <edge id="-7" from="6" to="1" priority="-1">
        <lane id="-7_0" index="0" allow="pedestrian" speed="13.89" length="140.30" width="2.00" shape="828.26,551.37 747.77,666.28"/>
        <lane id="-7_1" index="1" disallow="pedestrian" speed="13.89" length="140.30" shape="826.14,549.87 745.64,664.79"/>
        <lane id="-7_2" index="2" disallow="pedestrian" speed="13.89" length="140.30" shape="823.51,548.04 743.01,662.95"/>
    </edge>
    <edge id="-74" from="45" to="55" priority="-1">
        <lane id="-74_0" index="0" allow="pedestrian" speed="13.89" length="102.09" width="2.00" shape="706.79,958.52 607.73,933.80"/>
        <lane id="-74_1" index="1" disallow="pedestrian" speed="13.89" length="102.09" shape="707.42,956.00 608.36,931.28"/>
    </edge>
    <edge id="-78" from="77" to="55" priority="-1">
        <lane id="-78_0" index="0" allow="pedestrian" speed="13.89" length="86.72" width="2.00" shape="532.38,846.78 589.71,911.85"/>
        <lane id="-78_1" index="1" disallow="pedestrian" speed="13.89" length="86.72" shape="530.43,848.49 587.76,913.57"/>
    </edge>
    <edge id="-82" from="81" to="55" priority="-1">
        <lane id="-82_0" index="0" allow="pedestrian" speed="13.89" length="107.41" width="2.00" shape="474.82,945.65 579.83,923.08"/>
        <lane id="-82_1" index="1" disallow="pedestrian" speed="13.89" length="107.41" shape="475.36,948.19 580.37,925.62"/>
        <lane id="-82_2" index="2" disallow="pedestrian" speed="13.89" length="107.41" shape="476.03,951.32 581.05,928.75"/>
    </edge>
    <edge id="-84" from="83" to="60" priority="-1">
        <lane id="-84_0" index="0" allow="pedestrian" speed="13.89" length="94.80" width="2.00" shape="936.41,656.35 1004.07,722.76"/>
        <lane id="-84_1" index="1" disallow="pedestrian" speed="13.89" length="94.80" shape="934.59,658.21 1002.25,724.61"/>
        <lane id="-84_2" index="2" disallow="pedestrian" speed="13.89" length="94.80" shape="932.35,660.49 1000.01,726.89"/>
    </edge>
    <edge id="-86" from="85" to="60" priority="-1">
        <lane id="-86_0" index="0" allow="pedestrian" speed="13.89" length="115.75" width="2.00" shape="1101.93,825.01 1012.92,751.02"/>
        <lane id="-86_1" index="1" disallow="pedestrian" speed="13.89" length="115.75" shape="1103.60,823.01 1014.59,749.02"/>
        <lane id="-86_2" index="2" disallow="pedestrian" speed="13.89" length="115.75" shape="1105.64,820.55 1016.63,746.56"/>
    </edge>
    <edge id="-88" from="87" to="60" priority="-1">
        <lane id="-88_0" index="0" allow="pedestrian" speed="13.89" length="152.40" width="2.00" shape="938.90,887.49 1001.35,748.49"/>
        <lane id="-88_1" index="1" disallow="pedestrian" speed="13.89" length="152.40" shape="941.27,888.56 1003.73,749.55"/>
    </edge>
    <edge id="-91" from="22" to="68" priority="-1">
        <lane id="-91_0" index="0" allow="pedestrian" speed="13.89" length="110.63" width="2.00" shape="526.78,511.31 424.03,552.30"/>
        <lane id="-91_1" index="1" disallow="pedestrian" speed="13.89" length="110.63" shape="525.82,508.89 423.06,549.88"/>
    </edge>
    <edge id="-93" from="92" to="68" priority="-1">
        <lane id="-93_0" index="0" allow="pedestrian" speed="13.89" length="114.62" width="2.00" shape="347.40,445.31 407.27,543.04"/>
        <lane id="-93_1" index="1" disallow="pedestrian" speed="13.89" length="114.62" shape="345.18,446.67 405.05,544.40"/>
    </edge>
    <edge id="-96" from="87" to="47" priority="-1">
        <lane id="-96_0" index="0" allow="pedestrian" speed="13.89" length="130.34" width="2.00" shape="926.77,897.65 811.63,836.57"/>
        <lane id="-96_1" index="1" disallow="pedestrian" speed="13.89" length="130.34" shape="927.98,895.36 812.84,834.27"/>
    </edge>
    <edge id="-97" from="77" to="51" priority="-1">
        <lane id="-97_0" index="0" allow="pedestrian" speed="13.89" length="119.28" width="2.00" shape="520.51,831.40 594.10,737.53"/>
        <lane id="-97_1" index="1" disallow="pedestrian" speed="13.89" length="119.28" shape="522.55,833.01 596.15,739.14"/>
    </edge>
    <edge id="-98" from="81" to="77" priority="-1">
        <lane id="-98_0" index="0" allow="pedestrian" speed="13.89" length="99.76" width="2.00" shape="462.48,937.38 509.55,849.42"/>
        <lane id="-98_1" index="1" disallow="pedestrian" speed="13.89" length="99.76" shape="464.78,938.61 511.85,850.65"/>
    </edge>
    <edge id="102" from="81" to="101" priority="-1">
        <lane id="102_0" index="0" allow="pedestrian" speed="13.89" length="187.36" width="2.00" shape="452.92,962.14 269.19,998.81"/>
        <lane id="102_1" index="1" disallow="pedestrian" speed="13.89" length="187.36" shape="452.41,959.60 268.68,996.26"/>
    </edge>
    <edge id="11" from="1" to="10" priority="-1">
        <lane id="11_0" index="0" allow="pedestrian" speed="13.89" length="120.44" width="2.00" shape="735.57,683.79 700.13,798.90"/>
        <lane id="11_1" index="1" disallow="pedestrian" speed="13.89" length="120.44" shape="733.08,683.03 697.65,798.13"/>
    </edge>
    <edge id="110" from="81" to="109" priority="-1">
        <lane id="110_0" index="0" allow="pedestrian" speed="13.89" length="185.02" width="2.00" shape="474.87,964.06 609.59,1090.88"/>
        <lane id="110_1" index="1" disallow="pedestrian" speed="13.89" length="185.02" shape="473.09,965.95 607.81,1092.77"/>
        <lane id="110_2" index="2" disallow="pedestrian" speed="13.89" length="185.02" shape="470.89,968.28 605.61,1095.10"/>
    </edge>
    <edge id="116" from="83" to="115" priority="-1">
        <lane id="116_0" index="0" allow="pedestrian" speed="13.89" length="124.48" width="2.00" shape="930.92,644.66 1039.33,583.49"/>
        <lane id="116_1" index="1" disallow="pedestrian" speed="13.89" length="124.48" shape="932.20,646.93 1040.61,585.76"/>
    </edge>
    <edge id="21" from="1" to="20" priority="-1">
        <lane id="21_0" index="0" allow="pedestrian" speed="13.89" length="172.78" width="2.00" shape="748.81,670.26 904.66,744.84"/>
        <lane id="21_1" index="1" disallow="pedestrian" speed="13.89" length="172.78" shape="747.69,672.60 903.54,747.18"/>
        <lane id="21_2" index="2" disallow="pedestrian" speed="13.89" length="172.78" shape="746.31,675.49 902.16,750.07"/>
    </edge>
    <edge id="223" from="24" to="222" priority="-1">
        <lane id="223_0" index="0" allow="pedestrian" speed="13.89" length="126.72" width="2.00" shape="662.97,455.46 640.83,330.68"/>
        <lane id="223_1" index="1" disallow="pedestrian" speed="13.89" length="126.72" shape="665.53,455.00 643.39,330.23"/>
    </edge>
    <edge id="226" from="92" to="225" priority="-1">
        <lane id="226_0" index="0" allow="pedestrian" speed="13.89" length="116.56" width="2.00" shape="347.25,430.32 462.43,412.47"/>
        <lane id="226_1" index="1" disallow="pedestrian" speed="13.89" length="116.56" shape="347.65,432.89 462.83,415.04"/>
    </edge>
    <edge id="23" from="2" to="22" priority="-1">
        <lane id="23_0" index="0" allow="pedestrian" speed="13.89" length="70.20" width="2.00" shape="585.42,575.43 543.50,519.12"/>
        <lane id="23_1" index="1" disallow="pedestrian" speed="13.89" length="70.20" shape="587.50,573.88 545.59,517.56"/>
        <lane id="23_2" index="2" disallow="pedestrian" speed="13.89" length="70.20" shape="590.07,571.97 548.15,515.65"/>
    </edge>
    <edge id="230" from="92" to="229" priority="-1">
        <lane id="230_0" index="0" allow="pedestrian" speed="13.89" length="169.32" width="2.00" shape="332.05,448.61 224.14,579.09"/>
        <lane id="230_1" index="1" disallow="pedestrian" speed="13.89" length="169.32" shape="330.04,446.96 222.14,577.43"/>
    </edge>
    <edge id="232" from="92" to="231" priority="-1">
        <lane id="232_0" index="0" allow="pedestrian" speed="13.89" length="169.33" width="2.00" shape="329.48,428.11 329.48,258.78"/>
        <lane id="232_1" index="1" disallow="pedestrian" speed="13.89" length="169.33" shape="332.08,428.11 332.08,258.78"/>
        <lane id="232_2" index="2" disallow="pedestrian" speed="13.89" length="169.33" shape="335.28,428.11 335.28,258.78"/>
    </edge>
    <edge id="234" from="45" to="109" priority="-1">
        <lane id="234_0" index="0" allow="pedestrian" speed="13.89" length="162.20" width="2.00" shape="720.47,968.52 624.90,1099.58"/>
        <lane id="234_1" index="1" disallow="pedestrian" speed="13.89" length="162.20" shape="718.36,966.99 622.79,1098.05"/>
    </edge>
    <edge id="236" from="45" to="235" priority="-1">
        <lane id="236_0" index="0" allow="pedestrian" speed="13.89" length="139.38" width="2.00" shape="730.82,953.19 862.15,999.85"/>
        <lane id="236_1" index="1" disallow="pedestrian" speed="13.89" length="139.38" shape="729.95,955.64 861.28,1002.30"/>
        <lane id="236_2" index="2" disallow="pedestrian" speed="13.89" length="139.38" shape="728.88,958.65 860.21,1005.32"/>
    </edge>
    <edge id="238" from="101" to="237" priority="-1">
        <lane id="238_0" index="0" allow="pedestrian" speed="13.89" length="99.23" width="2.00" shape="263.99,1003.09 306.52,1092.74"/>
        <lane id="238_1" index="1" disallow="pedestrian" speed="13.89" length="99.23" shape="261.64,1004.20 304.17,1093.85"/>
    </edge>
    <edge id="240" from="101" to="239" priority="-1">
        <lane id="240_0" index="0" allow="pedestrian" speed="13.89" length="98.14" width="2.00" shape="256.25,982.37 282.86,887.90"/>
        <lane id="240_1" index="1" disallow="pedestrian" speed="13.89" length="98.14" shape="258.76,983.07 285.36,888.61"/>
    </edge>
    <edge id="246" from="101" to="245" priority="-1">
        <lane id="246_0" index="0" allow="pedestrian" speed="13.89" length="159.76" width="2.00" shape="243.71,997.20 112.51,906.04"/>
        <lane id="246_1" index="1" disallow="pedestrian" speed="13.89" length="159.76" shape="245.20,995.06 114.00,903.90"/>
        <lane id="246_2" index="2" disallow="pedestrian" speed="13.89" length="159.76" shape="247.02,992.44 115.82,901.27"/>
    </edge>
    <edge id="248" from="109" to="247" priority="-1">
        <lane id="248_0" index="0" allow="pedestrian" speed="13.89" length="170.48" width="2.00" shape="621.33,1108.61 708.40,1255.18"/>
        <lane id="248_1" index="1" disallow="pedestrian" speed="13.89" length="170.48" shape="619.10,1109.94 706.16,1256.51"/>
    </edge>
    <edge id="25" from="2" to="24" priority="-1">
        <lane id="25_0" index="0" allow="pedestrian" speed="13.89" length="116.43" width="2.00" shape="601.15,566.36 658.91,465.27"/>
        <lane id="25_1" index="1" disallow="pedestrian" speed="13.89" length="116.43" shape="603.40,567.65 661.17,466.56"/>
        <lane id="25_2" index="2" disallow="pedestrian" speed="13.89" length="116.43" shape="606.18,569.24 663.95,468.14"/>
    </edge>
    <edge id="250" from="115" to="249" priority="-1">
        <lane id="250_0" index="0" allow="pedestrian" speed="13.89" length="154.55" width="2.00" shape="1057.57,581.66 1204.44,629.75"/>
        <lane id="250_1" index="1" disallow="pedestrian" speed="13.89" length="154.55" shape="1056.76,584.13 1203.63,632.22"/>
    </edge>
    <edge id="258" from="115" to="257" priority="-1">
        <lane id="258_0" index="0" allow="pedestrian" speed="13.89" length="150.50" width="2.00" shape="1041.17,577.79 1041.97,427.29"/>
        <lane id="258_1" index="1" disallow="pedestrian" speed="13.89" length="150.50" shape="1043.77,577.80 1044.57,427.30"/>
        <lane id="258_2" index="2" disallow="pedestrian" speed="13.89" length="150.50" shape="1046.97,577.82 1047.77,427.32"/>
    </edge>
    <edge id="262" from="85" to="261" priority="-1">
        <lane id="262_0" index="0" allow="pedestrian" speed="13.89" length="96.31" width="2.00" shape="1120.02,834.49 1144.07,927.75"/>
        <lane id="262_1" index="1" disallow="pedestrian" speed="13.89" length="96.31" shape="1117.51,835.14 1141.55,928.40"/>
    </edge>
    <edge id="264" from="87" to="235" priority="-1">
        <lane id="264_0" index="0" allow="pedestrian" speed="13.89" length="115.11" width="2.00" shape="937.60,907.95 875.57,1004.91"/>
        <lane id="264_1" index="1" disallow="pedestrian" speed="13.89" length="115.11" shape="935.41,906.55 873.38,1003.51"/>
    </edge>
    <edge id="265" from="222" to="225" priority="-1">
        <lane id="265_0" index="0" allow="pedestrian" speed="13.89" length="174.24" width="2.00" shape="637.27,328.98 484.78,413.28"/>
        <lane id="265_1" index="1" disallow="pedestrian" speed="13.89" length="174.24" shape="636.01,326.71 483.52,411.00"/>
    </edge>
    <edge id="267" from="222" to="266" priority="-1">
        <lane id="267_0" index="0" allow="pedestrian" speed="13.89" length="145.80" width="2.00" shape="638.81,315.81 629.25,170.32"/>
        <lane id="267_1" index="1" disallow="pedestrian" speed="13.89" length="145.80" shape="641.41,315.63 631.84,170.15"/>
    </edge>
    <edge id="276" from="225" to="275" priority="-1">
        <lane id="276_0" index="0" allow="pedestrian" speed="13.89" length="195.83" width="2.00" shape="465.93,408.30 401.16,223.49"/>
        <lane id="276_1" index="1" disallow="pedestrian" speed="13.89" length="195.83" shape="468.38,407.44 403.61,222.63"/>
    </edge>
    <edge id="278" from="229" to="277" priority="-1">
        <lane id="278_0" index="0" allow="pedestrian" speed="13.89" length="114.35" width="2.00" shape="201.48,578.80 116.97,501.76"/>
        <lane id="278_1" index="1" disallow="pedestrian" speed="13.89" length="114.35" shape="203.23,576.88 118.72,499.83"/>
        <lane id="278_2" index="2" disallow="pedestrian" speed="13.89" length="114.35" shape="205.39,574.51 120.88,497.47"/>
    </edge>
    <edge id="284" from="229" to="283" priority="-1">
        <lane id="284_0" index="0" allow="pedestrian" speed="13.89" length="125.51" width="2.00" shape="203.06,590.46 82.83,626.47"/>
        <lane id="284_1" index="1" disallow="pedestrian" speed="13.89" length="125.51" shape="202.32,587.97 82.09,623.98"/>
    </edge>
    <edge id="292" from="229" to="291" priority="-1">
        <lane id="292_0" index="0" allow="pedestrian" speed="13.89" length="190.74" width="2.00" shape="219.17,596.35 203.22,786.42"/>
        <lane id="292_1" index="1" disallow="pedestrian" speed="13.89" length="190.74" shape="216.58,596.13 200.63,786.20"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" allow="pedestrian" speed="13.89" length="143.82" width="2.00" shape="722.23,672.31 602.20,593.09"/>
        <lane id="3_1" index="1" disallow="pedestrian" speed="13.89" length="143.82" shape="723.66,670.14 603.63,590.92"/>
        <lane id="3_2" index="2" disallow="pedestrian" speed="13.89" length="143.82" shape="725.43,667.47 605.39,588.25"/>
    </edge>
    <edge id="332" from="229" to="331" priority="-1">
        <lane id="332_0" index="0" allow="pedestrian" speed="13.89" length="112.12" width="2.00" shape="228.62,589.57 304.30,672.30"/>
        <lane id="332_1" index="1" disallow="pedestrian" speed="13.89" length="112.12" shape="226.70,591.33 302.38,674.05"/>
    </edge>
    <edge id="334" from="231" to="333" priority="-1">
        <lane id="334_0" index="0" allow="pedestrian" speed="13.89" length="165.87" width="2.00" shape="327.97,235.86 281.16,76.73"/>
        <lane id="334_1" index="1" disallow="pedestrian" speed="13.89" length="165.87" shape="330.46,235.12 283.66,75.99"/>
    </edge>
    <edge id="336" from="231" to="335" priority="-1">
        <lane id="336_0" index="0" allow="pedestrian" speed="13.89" length="134.40" width="2.00" shape="319.42,251.74 196.22,198.04"/>
        <lane id="336_1" index="1" disallow="pedestrian" speed="13.89" length="134.40" shape="320.46,249.36 197.26,195.66"/>
        <lane id="336_2" index="2" disallow="pedestrian" speed="13.89" length="134.40" shape="321.74,246.43 198.54,192.73"/>
    </edge>
    <edge id="337" from="43" to="257" priority="-1">
        <lane id="337_0" index="0" allow="pedestrian" speed="13.89" length="186.01" width="2.00" shape="852.58,422.53 1038.33,412.81"/>
        <lane id="337_1" index="1" disallow="pedestrian" speed="13.89" length="186.01" shape="852.71,425.13 1038.46,415.40"/>
    </edge>
    <edge id="340" from="235" to="339" priority="-1">
        <lane id="340_0" index="0" allow="pedestrian" speed="13.89" length="105.74" width="2.00" shape="875.51,1008.52 929.36,1099.52"/>
        <lane id="340_1" index="1" disallow="pedestrian" speed="13.89" length="105.74" shape="873.27,1009.84 927.12,1100.85"/>
        <lane id="340_2" index="2" disallow="pedestrian" speed="13.89" length="105.74" shape="870.52,1011.47 924.37,1102.48"/>
    </edge>
    <edge id="342" from="237" to="341" priority="-1">
        <lane id="342_0" index="0" allow="pedestrian" speed="13.89" length="99.54" width="2.00" shape="307.91,1111.69 246.60,1190.11"/>
        <lane id="342_1" index="1" disallow="pedestrian" speed="13.89" length="99.54" shape="305.86,1110.09 244.55,1188.51"/>
        <lane id="342_2" index="2" disallow="pedestrian" speed="13.89" length="99.54" shape="303.34,1108.11 242.03,1186.54"/>
    </edge>
    <edge id="344" from="237" to="343" priority="-1">
        <lane id="344_0" index="0" allow="pedestrian" speed="13.89" length="203.98" width="2.00" shape="315.73,1096.17 515.99,1134.97"/>
        <lane id="344_1" index="1" disallow="pedestrian" speed="13.89" length="203.98" shape="315.24,1098.72 515.49,1137.52"/>
        <lane id="344_2" index="2" disallow="pedestrian" speed="13.89" length="203.98" shape="314.63,1101.86 514.88,1140.66"/>
    </edge>
    <edge id="346" from="245" to="291" priority="-1">
        <lane id="346_0" index="0" allow="pedestrian" speed="13.89" length="123.97" width="2.00" shape="111.74,882.11 193.49,788.92"/>
        <lane id="346_1" index="1" disallow="pedestrian" speed="13.89" length="123.97" shape="113.69,883.82 195.45,790.63"/>
    </edge>
    <edge id="349" from="247" to="348" priority="-1">
        <lane id="349_0" index="0" allow="pedestrian" speed="13.89" length="195.09" width="2.00" shape="722.70,1281.68 762.32,1472.71"/>
        <lane id="349_1" index="1" disallow="pedestrian" speed="13.89" length="195.09" shape="720.16,1282.21 759.77,1473.24"/>
        <lane id="349_2" index="2" disallow="pedestrian" speed="13.89" length="195.09" shape="717.02,1282.86 756.64,1473.89"/>
    </edge>
    <edge id="353" from="247" to="352" priority="-1">
        <lane id="353_0" index="0" allow="pedestrian" speed="13.89" length="151.68" width="2.00" shape="727.85,1271.07 873.34,1313.95"/>
        <lane id="353_1" index="1" disallow="pedestrian" speed="13.89" length="151.68" shape="727.12,1273.56 872.60,1316.45"/>
    </edge>
    <edge id="377" from="247" to="376" priority="-1">
        <lane id="377_0" index="0" allow="pedestrian" speed="13.89" length="197.45" width="2.00" shape="697.36,1279.22 500.14,1288.81"/>
        <lane id="377_1" index="1" disallow="pedestrian" speed="13.89" length="197.45" shape="697.23,1276.62 500.01,1286.21"/>
        <lane id="377_2" index="2" disallow="pedestrian" speed="13.89" length="197.45" shape="697.08,1273.42 499.86,1283.02"/>
    </edge>
    <edge id="378" from="249" to="85" priority="-1">
        <lane id="378_0" index="0" allow="pedestrian" speed="13.89" length="182.51" width="2.00" shape="1211.96,650.21 1127.97,812.25"/>
        <lane id="378_1" index="1" disallow="pedestrian" speed="13.89" length="182.51" shape="1209.65,649.01 1125.66,811.05"/>
        <lane id="378_2" index="2" disallow="pedestrian" speed="13.89" length="182.51" shape="1206.81,647.54 1122.82,809.58"/>
    </edge>
    <edge id="382" from="249" to="381" priority="-1">
        <lane id="382_0" index="0" allow="pedestrian" speed="13.89" length="172.41" width="2.00" shape="1214.70,626.42 1336.07,503.96"/>
        <lane id="382_1" index="1" disallow="pedestrian" speed="13.89" length="172.41" shape="1216.55,628.25 1337.91,505.79"/>
    </edge>
    <edge id="390" from="249" to="389" priority="-1">
        <lane id="390_0" index="0" allow="pedestrian" speed="13.89" length="173.58" width="2.00" shape="1225.07,642.97 1328.73,782.20"/>
        <lane id="390_1" index="1" disallow="pedestrian" speed="13.89" length="173.58" shape="1222.98,644.53 1326.65,783.75"/>
        <lane id="390_2" index="2" disallow="pedestrian" speed="13.89" length="173.58" shape="1220.42,646.44 1324.08,785.66"/>
    </edge>
    <edge id="392" from="257" to="391" priority="-1">
        <lane id="392_0" index="0" allow="pedestrian" speed="13.89" length="205.62" width="2.00" shape="1061.00,411.12 1265.71,391.81"/>
        <lane id="392_1" index="1" disallow="pedestrian" speed="13.89" length="205.62" shape="1061.24,413.71 1265.95,394.40"/>
    </edge>
    <edge id="41" from="2" to="40" priority="-1">
        <lane id="41_0" index="0" allow="pedestrian" speed="13.89" length="78.89" width="2.00" shape="594.55,594.88 526.73,635.19"/>
        <lane id="41_1" index="1" disallow="pedestrian" speed="13.89" length="78.89" shape="593.22,592.65 525.40,632.95"/>
        <lane id="41_2" index="2" disallow="pedestrian" speed="13.89" length="78.89" shape="591.58,589.90 523.77,630.20"/>
    </edge>
    <edge id="416" from="257" to="415" priority="-1">
        <lane id="416_0" index="0" allow="pedestrian" speed="13.89" length="133.40" width="2.00" shape="1043.63,405.84 1064.67,274.11"/>
        <lane id="416_1" index="1" disallow="pedestrian" speed="13.89" length="133.40" shape="1046.19,406.25 1067.24,274.52"/>
        <lane id="416_2" index="2" disallow="pedestrian" speed="13.89" length="133.40" shape="1049.35,406.76 1070.40,275.03"/>
    </edge>
    <edge id="418" from="261" to="417" priority="-1">
        <lane id="418_0" index="0" allow="pedestrian" speed="13.89" length="198.04" width="2.00" shape="1156.33,942.79 1289.62,1089.25"/>
        <lane id="418_1" index="1" disallow="pedestrian" speed="13.89" length="198.04" shape="1154.40,944.54 1287.70,1091.00"/>
        <lane id="418_2" index="2" disallow="pedestrian" speed="13.89" length="198.04" shape="1152.04,946.69 1285.33,1093.15"/>
    </edge>
    <edge id="42" from="6" to="24" priority="-1">
        <lane id="42_0" index="0" allow="pedestrian" speed="13.89" length="155.45" width="2.00" shape="814.17,538.43 674.29,470.63"/>
        <lane id="42_1" index="1" disallow="pedestrian" speed="13.89" length="155.45" shape="815.30,536.09 675.42,468.29"/>
    </edge>
    <edge id="424" from="261" to="423" priority="-1">
        <lane id="424_0" index="0" allow="pedestrian" speed="13.89" length="175.89" width="2.00" shape="1141.68,953.49 1082.54,1119.13"/>
        <lane id="424_1" index="1" disallow="pedestrian" speed="13.89" length="175.89" shape="1139.23,952.61 1080.09,1118.26"/>
    </edge>
    <edge id="425" from="85" to="389" priority="-1">
        <lane id="425_0" index="0" allow="pedestrian" speed="13.89" length="189.27" width="2.00" shape="1130.05,815.24 1317.96,792.56"/>
        <lane id="425_1" index="1" disallow="pedestrian" speed="13.89" length="189.27" shape="1130.36,817.82 1318.27,795.14"/>
        <lane id="425_2" index="2" disallow="pedestrian" speed="13.89" length="189.27" shape="1130.74,821.00 1318.65,798.32"/>
    </edge>
    <edge id="429" from="266" to="428" priority="-1">
        <lane id="429_0" index="0" allow="pedestrian" speed="13.89" length="164.37" width="2.00" shape="619.62,148.53 542.29,3.48"/>
        <lane id="429_1" index="1" disallow="pedestrian" speed="13.89" length="164.37" shape="621.91,147.31 544.58,2.26"/>
        <lane id="429_2" index="2" disallow="pedestrian" speed="13.89" length="164.37" shape="624.74,145.80 547.41,0.75"/>
    </edge>
    <edge id="431" from="266" to="430" priority="-1">
        <lane id="431_0" index="0" allow="pedestrian" speed="13.89" length="111.15" width="2.00" shape="625.86,168.31 524.66,214.28"/>
        <lane id="431_1" index="1" disallow="pedestrian" speed="13.89" length="111.15" shape="624.79,165.94 523.58,211.91"/>
        <lane id="431_2" index="2" disallow="pedestrian" speed="13.89" length="111.15" shape="623.47,163.03 522.26,209.00"/>
    </edge>
    <edge id="44" from="6" to="43" priority="-1">
        <lane id="44_0" index="0" allow="pedestrian" speed="13.89" length="95.85" width="2.00" shape="821.36,529.02 835.89,434.28"/>
        <lane id="44_1" index="1" disallow="pedestrian" speed="13.89" length="95.85" shape="823.93,529.42 838.46,434.67"/>
        <lane id="44_2" index="2" disallow="pedestrian" speed="13.89" length="95.85" shape="827.09,529.90 841.62,435.16"/>
    </edge>
    <edge id="447" from="266" to="446" priority="-1">
        <lane id="447_0" index="0" allow="pedestrian" speed="13.89" length="168.78" width="2.00" shape="633.68,143.37 735.13,8.48"/>
        <lane id="447_1" index="1" disallow="pedestrian" speed="13.89" length="168.78" shape="635.76,144.93 737.20,10.04"/>
        <lane id="447_2" index="2" disallow="pedestrian" speed="13.89" length="168.78" shape="638.32,146.86 739.76,11.97"/>
    </edge>
    <edge id="450" from="277" to="283" priority="-1">
        <lane id="450_0" index="0" allow="pedestrian" speed="13.89" length="118.49" width="2.00" shape="113.27,502.76 77.86,615.83"/>
        <lane id="450_1" index="1" disallow="pedestrian" speed="13.89" length="118.49" shape="110.79,501.98 75.38,615.06"/>
    </edge>
    <edge id="452" from="277" to="451" priority="-1">
        <lane id="452_0" index="0" allow="pedestrian" speed="13.89" length="100.79" width="2.00" shape="100.18,495.08 -0.43,489.17"/>
        <lane id="452_1" index="1" disallow="pedestrian" speed="13.89" length="100.79" shape="100.33,492.48 -0.28,486.57"/>
        <lane id="452_2" index="2" disallow="pedestrian" speed="13.89" length="100.79" shape="100.52,489.29 -0.09,483.38"/>
    </edge>
    <edge id="46" from="10" to="45" priority="-1">
        <lane id="46_0" index="0" allow="pedestrian" speed="13.89" length="118.51" width="2.00" shape="698.96,826.29 723.68,942.20"/>
        <lane id="46_1" index="1" disallow="pedestrian" speed="13.89" length="118.51" shape="696.41,826.84 721.14,942.74"/>
    </edge>
    <edge id="48" from="10" to="47" priority="-1">
        <lane id="48_0" index="0" allow="pedestrian" speed="13.89" length="94.58" width="2.00" shape="701.34,809.09 795.26,820.23"/>
        <lane id="48_1" index="1" disallow="pedestrian" speed="13.89" length="94.58" shape="701.04,811.67 794.96,822.81"/>
    </edge>
    <edge id="52" from="10" to="51" priority="-1">
        <lane id="52_0" index="0" allow="pedestrian" speed="13.89" length="96.15" width="2.00" shape="677.57,805.11 606.23,740.66"/>
        <lane id="52_1" index="1" disallow="pedestrian" speed="13.89" length="96.15" shape="679.31,803.18 607.97,738.73"/>
    </edge>
    <edge id="56" from="10" to="55" priority="-1">
        <lane id="56_0" index="0" allow="pedestrian" speed="13.89" length="117.85" width="2.00" shape="684.17,827.88 609.34,918.91"/>
        <lane id="56_1" index="1" disallow="pedestrian" speed="13.89" length="117.85" shape="682.17,826.23 607.33,917.26"/>
    </edge>
    <edge id="57" from="20" to="47" priority="-1">
        <lane id="57_0" index="0" allow="pedestrian" speed="13.89" length="100.96" width="2.00" shape="904.25,771.85 816.99,822.63"/>
        <lane id="57_1" index="1" disallow="pedestrian" speed="13.89" length="100.96" shape="902.95,769.60 815.68,820.38"/>
        <lane id="57_2" index="2" disallow="pedestrian" speed="13.89" length="100.96" shape="901.34,766.84 814.07,817.62"/>
    </edge>
    <edge id="61" from="20" to="60" priority="-1">
        <lane id="61_0" index="0" allow="pedestrian" speed="13.89" length="78.93" width="2.00" shape="917.38,749.39 994.90,734.51"/>
        <lane id="61_1" index="1" disallow="pedestrian" speed="13.89" length="78.93" shape="917.87,751.95 995.39,737.06"/>
        <lane id="61_2" index="2" disallow="pedestrian" speed="13.89" length="78.93" shape="918.48,755.09 995.99,740.20"/>
    </edge>
    <edge id="64" from="40" to="51" priority="-1">
        <lane id="64_0" index="0" allow="pedestrian" speed="13.89" length="115.02" width="2.00" shape="525.04,639.89 604.58,722.97"/>
        <lane id="64_1" index="1" disallow="pedestrian" speed="13.89" length="115.02" shape="523.16,641.69 602.70,724.77"/>
        <lane id="64_2" index="2" disallow="pedestrian" speed="13.89" length="115.02" shape="520.85,643.90 600.39,726.98"/>
    </edge>
    <edge id="65" from="40" to="22" priority="-1">
        <lane id="65_0" index="0" allow="pedestrian" speed="13.89" length="103.95" width="2.00" shape="507.03,619.09 528.76,517.43"/>
        <lane id="65_1" index="1" disallow="pedestrian" speed="13.89" length="103.95" shape="509.58,619.63 531.31,517.97"/>
        <lane id="65_2" index="2" disallow="pedestrian" speed="13.89" length="103.95" shape="512.71,620.30 534.44,518.64"/>
    </edge>
    <edge id="69" from="40" to="68" priority="-1">
        <lane id="69_0" index="0" allow="pedestrian" speed="13.89" length="102.66" width="2.00" shape="496.18,629.40 416.20,565.04"/>
        <lane id="69_1" index="1" disallow="pedestrian" speed="13.89" length="102.66" shape="497.81,627.37 417.83,563.01"/>
    </edge>
    <edge id="7" from="1" to="6" priority="-1">
        <lane id="7_0" index="0" allow="pedestrian" speed="13.89" length="140.30" width="2.00" shape="735.64,657.79 816.14,542.87"/>
        <lane id="7_1" index="1" disallow="pedestrian" speed="13.89" length="140.30" shape="737.77,659.28 818.27,544.37"/>
        <lane id="7_2" index="2" disallow="pedestrian" speed="13.89" length="140.30" shape="740.39,661.12 820.89,546.20"/>
    </edge>
    <edge id="74" from="55" to="45" priority="-1">
        <lane id="74_0" index="0" allow="pedestrian" speed="13.89" length="102.09" width="2.00" shape="610.54,922.54 709.59,947.27"/>
        <lane id="74_1" index="1" disallow="pedestrian" speed="13.89" length="102.09" shape="609.91,925.07 708.96,949.79"/>
        <lane id="74_2" index="2" disallow="pedestrian" speed="13.89" length="102.09" shape="609.13,928.17 708.19,952.89"/>
    </edge>
    <edge id="78" from="55" to="77" priority="-1">
        <lane id="78_0" index="0" allow="pedestrian" speed="13.89" length="86.72" width="2.00" shape="581.00,919.52 523.68,854.44"/>
        <lane id="78_1" index="1" disallow="pedestrian" speed="13.89" length="86.72" shape="582.95,917.80 525.63,852.72"/>
        <lane id="78_2" index="2" disallow="pedestrian" speed="13.89" length="86.72" shape="585.35,915.68 528.03,850.61"/>
    </edge>
    <edge id="82" from="55" to="81" priority="-1">
        <lane id="82_0" index="0" allow="pedestrian" speed="13.89" length="107.41" width="2.00" shape="582.94,937.55 477.93,960.12"/>
        <lane id="82_1" index="1" disallow="pedestrian" speed="13.89" length="107.41" shape="582.39,935.00 477.38,957.57"/>
        <lane id="82_2" index="2" disallow="pedestrian" speed="13.89" length="107.41" shape="581.72,931.88 476.71,954.44"/>
    </edge>
    <edge id="84" from="60" to="83" priority="-1">
        <lane id="84_0" index="0" allow="pedestrian" speed="13.89" length="94.80" width="2.00" shape="995.95,731.03 928.29,664.63"/>
        <lane id="84_1" index="1" disallow="pedestrian" speed="13.89" length="94.80" shape="997.77,729.18 930.11,662.77"/>
    </edge>
    <edge id="86" from="60" to="85" priority="-1">
        <lane id="86_0" index="0" allow="pedestrian" speed="13.89" length="115.75" width="2.00" shape="1020.34,742.10 1109.35,816.09"/>
        <lane id="86_1" index="1" disallow="pedestrian" speed="13.89" length="115.75" shape="1018.68,744.10 1107.69,818.09"/>
    </edge>
    <edge id="88" from="60" to="87" priority="-1">
        <lane id="88_0" index="0" allow="pedestrian" speed="13.89" length="152.40" width="2.00" shape="1009.02,751.93 946.56,890.94"/>
        <lane id="88_1" index="1" disallow="pedestrian" speed="13.89" length="152.40" shape="1006.64,750.86 944.19,889.87"/>
    </edge>
    <edge id="91" from="68" to="22" priority="-1">
        <lane id="91_0" index="0" allow="pedestrian" speed="13.89" length="110.63" width="2.00" shape="420.91,544.50 523.67,503.51"/>
        <lane id="91_1" index="1" disallow="pedestrian" speed="13.89" length="110.63" shape="421.88,546.91 524.63,505.92"/>
    </edge>
    <edge id="93" from="68" to="92" priority="-1">
        <lane id="93_0" index="0" allow="pedestrian" speed="13.89" length="114.62" width="2.00" shape="397.37,549.10 337.51,451.37"/>
        <lane id="93_1" index="1" disallow="pedestrian" speed="13.89" length="114.62" shape="399.59,547.75 339.72,450.01"/>
        <lane id="93_2" index="2" disallow="pedestrian" speed="13.89" length="114.62" shape="402.32,546.07 342.45,448.34"/>
    </edge>
    <edge id="96" from="47" to="87" priority="-1">
        <lane id="96_0" index="0" allow="pedestrian" speed="13.89" length="130.34" width="2.00" shape="817.06,826.32 932.20,887.41"/>
        <lane id="96_1" index="1" disallow="pedestrian" speed="13.89" length="130.34" shape="815.84,828.62 930.98,889.70"/>
        <lane id="96_2" index="2" disallow="pedestrian" speed="13.89" length="130.34" shape="814.34,831.45 929.48,892.53"/>
    </edge>
    <edge id="97" from="51" to="77" priority="-1">
        <lane id="97_0" index="0" allow="pedestrian" speed="13.89" length="119.28" width="2.00" shape="600.71,742.72 527.12,836.59"/>
        <lane id="97_1" index="1" disallow="pedestrian" speed="13.89" length="119.28" shape="598.67,741.11 525.07,834.98"/>
    </edge>
    <edge id="98" from="77" to="81" priority="-1">
        <lane id="98_0" index="0" allow="pedestrian" speed="13.89" length="99.76" width="2.00" shape="519.78,854.90 472.71,942.85"/>
        <lane id="98_1" index="1" disallow="pedestrian" speed="13.89" length="99.76" shape="517.49,853.67 470.42,941.63"/>
        <lane id="98_2" index="2" disallow="pedestrian" speed="13.89" length="99.76" shape="514.67,852.16 467.60,940.12"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrrryrrrr"/>
        <phase duration="32" state="gGGgrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="10" type="static" programID="0" offset="0">
        <phase duration="13" state="rrrrrrrrrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrryyyyrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrrrGGGgrrrrgGggrrrGr"/>
        <phase duration="5"  state="rrrrrrrrrGGGgrrrrgGggrrrrr"/>
        <phase duration="3"  state="rrrrrrrrryyyyrrrryyyyrrrrr"/>
        <phase duration="15" state="gGGGgrrrrrrrrrrrrrrrrrGrrG"/>
        <phase duration="5"  state="gGGGgrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrgGGgrrrrrrrrrrrrGrGrr"/>
        <phase duration="5"  state="rrrrrgGGgrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="101" type="static" programID="0" offset="0">
        <phase duration="24" state="GGggrrrrrrGGGrrrr"/>
        <phase duration="3"  state="GGggrrrrrryyyrrrr"/>
        <phase duration="6"  state="GGGGrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrrr"/>
        <phase duration="19" state="rrrrgGgrrrrrrGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryyyrrrrrrrrrr"/>
        <phase duration="19" state="rrrrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="rrrrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="rrrrrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="109" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="Ggrryyrrr"/>
        <phase duration="6"  state="GGrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
        <phase duration="32" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="2" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrrr"/>
        <phase duration="32" state="rrrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="22" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="37" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="229" type="static" programID="0" offset="0">
        <phase duration="18" state="GGGGgrrrrgGggrrrrrrrrrGrrr"/>
        <phase duration="5"  state="GGGGgrrrrgGggrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrryyyyrrrrrrrrrrrrr"/>
        <phase duration="19" state="rrrrrGGGgrrrrgGggrrrrrrGrr"/>
        <phase duration="5"  state="rrrrrGGGgrrrrgGggrrrrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrryyyyrrrrrrrrr"/>
        <phase duration="19" state="rrrrrrrrrrrrrrrrrgGGgGrrGr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrgGGgrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrrrrrryyyyrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrGGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="231" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyGgrrrrr"/>
        <phase duration="6"  state="rrGGrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
        <phase duration="32" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="235" type="static" programID="0" offset="0">
        <phase duration="33" state="GgrrgGGrGr"/>
        <phase duration="5"  state="GgrrgGGrrr"/>
        <phase duration="3"  state="Ggrryyyrrr"/>
        <phase duration="6"  state="GGrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
        <phase duration="32" state="rrggrrrGrG"/>
        <phase duration="5"  state="rrggrrrrrr"/>
        <phase duration="3"  state="rryyrrrrrr"/>
    </tlLogic>
    <tlLogic id="24" type="static" programID="0" offset="0">
        <phase duration="33" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyGgrrr"/>
        <phase duration="6"  state="rrrrGGrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
        <phase duration="32" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="247" type="static" programID="0" offset="0">
        <phase duration="28" state="rrrrgGGgrrrrGGgGrrr"/>
        <phase duration="5"  state="rrrrgGGgrrrrGGgrrrr"/>
        <phase duration="3"  state="rrrryyygrrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrrryrrrr"/>
        <phase duration="27" state="gGGgrrrrGGGgrrrrrrG"/>
        <phase duration="5"  state="gGGgrrrrGGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="257" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="32" state="gGGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="261" type="static" programID="0" offset="0">
        <phase duration="37" state="GGGGGgrrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrrr"/>
        <phase duration="32" state="rrrrrrGGgGrr"/>
        <phase duration="5"  state="rrrrrrGGgrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
        <phase duration="5"  state="rrrrrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="266" type="static" programID="0" offset="0">
        <phase duration="32" state="rrrrGGGgrrrrgGGgrrGr"/>
        <phase duration="5"  state="rrrrGGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
        <phase duration="32" state="gGGgrrrrGGGgrrrrrrrG"/>
        <phase duration="5"  state="gGGgrrrrGGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="277" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGGgrrrrrG"/>
        <phase duration="5"  state="gGGGgrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrr"/>
        <phase duration="37" state="rrrrrgggGGr"/>
        <phase duration="5"  state="rrrrrgggrrr"/>
        <phase duration="3"  state="rrrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="40" type="static" programID="0" offset="0">
        <phase duration="13" state="rrrrrrrrrgGGGrrGr"/>
        <phase duration="5"  state="rrrrrrrrrgGGGrrrr"/>
        <phase duration="3"  state="rrrrrrrrryyyyrrrr"/>
        <phase duration="15" state="rrrgGgrrrrrrrGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrrrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrrrrrrr"/>
        <phase duration="15" state="GGgrrrrrrrrrrrGrr"/>
        <phase duration="5"  state="GGgrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="rrrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="rrrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="45" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="55" type="static" programID="0" offset="0">
        <phase duration="13" state="rrrrrrrrrgGGGrrGr"/>
        <phase duration="5"  state="rrrrrrrrrgGGGrrrr"/>
        <phase duration="3"  state="rrrrrrrrryyyyrrrr"/>
        <phase duration="15" state="rrrgGgrrrrrrrGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrrrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrrrrrrr"/>
        <phase duration="15" state="GGgrrrrrrrrrrrGrr"/>
        <phase duration="5"  state="GGgrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="rrrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="rrrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="6" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrgGGrGr"/>
        <phase duration="5"  state="GGgrrgGGrrr"/>
        <phase duration="3"  state="yyyrryyyrrr"/>
        <phase duration="37" state="rrrggrrrGrG"/>
        <phase duration="5"  state="rrrggrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrr"/>
    </tlLogic>
    <tlLogic id="60" type="static" programID="0" offset="0">
        <phase duration="13" state="gGGrrrrrrrrrrrrG"/>
        <phase duration="5"  state="gGGrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="rrrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="rrrrrryyyrrrrrrr"/>
        <phase duration="15" state="rrrGGgrrrrrrrrGr"/>
        <phase duration="5"  state="rrrGGgrrrrrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrrrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrrrrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="81" type="static" programID="0" offset="0">
        <phase duration="28" state="rrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryygrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrryrrrr"/>
        <phase duration="28" state="gGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrryygrrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrryrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="85" type="static" programID="0" offset="0">
        <phase duration="28" state="GGGgrrrrgGgrrrrGrr"/>
        <phase duration="5"  state="GGGgrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryygrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrryrrrrrrr"/>
        <phase duration="27" state="rrrrggggrrrgGGrrGr"/>
        <phase duration="5"  state="rrrrggggrrrgGGrrrr"/>
        <phase duration="3"  state="rrrryyyyrrryyyrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="87" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="92" type="static" programID="0" offset="0">
        <phase duration="28" state="GGGgrrrgGgrrrrGrr"/>
        <phase duration="5"  state="GGGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyrrrrrrr"/>
        <phase duration="27" state="rrrrgGgrrrGGgGrrr"/>
        <phase duration="5"  state="rrrrgGgrrrGGgrrrr"/>
        <phase duration="3"  state="rrrryygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrryrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="734.87" y="671.79" incLanes="-21_0 -21_1 -21_2 -7_0 -7_1 -7_2 -3_0 -3_1 -11_0 -11_1 -11_2 :1_w1_0 :1_w2_0 :1_w3_0 :1_w0_0" intLanes=":1_15_0 :1_1_0 :1_1_1 :1_16_0 :1_17_0 :1_5_0 :1_18_0 :1_19_0 :1_8_0 :1_8_1 :1_20_0 :1_21_0 :1_12_0 :1_12_1 :1_22_0 :1_c0_0 :1_c1_0 :1_c2_0 :1_c3_0" shape="741.99,684.51 749.24,669.35 748.37,668.69 748.17,668.30 748.15,667.86 748.28,667.38 748.58,666.85 734.82,657.21 733.56,658.92 732.43,660.25 731.42,661.20 730.54,661.78 729.79,661.98 729.17,661.80 721.68,673.15 723.36,674.89 723.80,675.98 723.97,677.20 723.88,678.57 723.53,680.09 736.52,684.09 737.39,683.28 738.19,683.24 739.21,683.43 740.48,683.85">
        <request index="0"  response="1001000000000100000" foes="1001000010000100000" cont="1"/>
        <request index="1"  response="0101111100001100000" foes="0101111110001100000" cont="0"/>
        <request index="2"  response="0101111100001100000" foes="0101111110001100000" cont="0"/>
        <request index="3"  response="0011111001101100000" foes="0011111001101100000" cont="1"/>
        <request index="4"  response="0011000000000000000" foes="0011000001100000000" cont="1"/>
        <request index="5"  response="1010000010000001001" foes="1010100011100001111" cont="0"/>
        <request index="6"  response="0110011010000001000" foes="0110011011100001110" cont="1"/>
        <request index="7"  response="0110011000000000000" foes="0110011000000000000" cont="1"/>
        <request index="8"  response="0101111000001110000" foes="0101111000001111000" cont="0"/>
        <request index="9"  response="0101111000001110000" foes="0101111000001111000" cont="0"/>
        <request index="10" response="1100111000001100111" foes="1100111000001100111" cont="1"/>
        <request index="11" response="1100000000000000000" foes="1100000000000000110" cont="1"/>
        <request index="12" response="1010000010010000000" foes="1010000011111001110" cont="0"/>
        <request index="13" response="1010000010000001000" foes="1010000011111001110" cont="0"/>
        <request index="14" response="1001000010000101000" foes="1001000011100101110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100001100011111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000011000011111000" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000000111111000110" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111110000100001" cont="0"/>
    </junction>
    <junction id="10" type="traffic_light" x="691.65" y="812.17" incLanes="-46_0 -46_1 -46_2 -48_0 -48_1 11_0 11_1 -52_0 -52_1 -52_2 -56_0 -56_1 :10_w1_0 :10_w2_0 :10_w3_0 :10_w4_0 :10_w0_0" intLanes=":10_21_0 :10_22_0 :10_2_0 :10_2_1 :10_23_0 :10_24_0 :10_25_0 :10_7_0 :10_26_0 :10_27_0 :10_28_0 :10_11_0 :10_29_0 :10_30_0 :10_31_0 :10_15_0 :10_32_0 :10_33_0 :10_18_0 :10_34_0 :10_35_0 :10_c0_0 :10_c1_0 :10_c2_0 :10_c3_0 :10_c4_0" shape="686.63,828.92 699.94,826.09 699.48,823.68 699.22,821.72 699.17,820.22 699.32,819.17 699.68,818.57 700.24,818.42 701.46,808.10 700.08,806.95 699.86,805.69 699.96,803.98 700.37,801.81 701.09,799.19 688.09,795.19 687.60,796.10 687.28,796.29 686.91,796.29 686.49,796.12 686.02,795.76 676.90,805.85 679.01,808.20 680.27,810.68 680.69,813.29 680.28,816.03 679.02,818.90 676.91,821.91 684.95,828.51 685.70,827.87 686.00,827.84 686.26,828.01 686.47,828.37">
        <request index="0"  response="10001000010000000001000000" foes="10001000010000100001000000" cont="1"/>
        <request index="1"  response="01001110110001000001000000" foes="01001111110001100011000000" cont="1"/>
        <request index="2"  response="00101110001111000001000000" foes="00101111001111100111000000" cont="0"/>
        <request index="3"  response="00101110001101000101000000" foes="00101111001111100111000000" cont="0"/>
        <request index="4"  response="00011110001100011101000000" foes="00011110001100011111000000" cont="1"/>
        <request index="5"  response="00011100001000010000000000" foes="00011100001000010000000000" cont="1"/>
        <request index="6"  response="10010100011000110000011111" foes="10010100011000110000011111" cont="1"/>
        <request index="7"  response="01010011111001010000011110" foes="01010011111001110000011110" cont="0"/>
        <request index="8"  response="00110010000101110000011100" foes="00110010000101110000011100" cont="1"/>
        <request index="9"  response="00110000000100000000010000" foes="00110010000100000000010000" cont="1"/>
        <request index="10" response="00101000001100000111110000" foes="00101110001100000111110000" cont="1"/>
        <request index="11" response="10100000011100000111001111" foes="10100110011100000111001111" cont="0"/>
        <request index="12" response="01100001111100000110001110" foes="01100001111100000110001110" cont="1"/>
        <request index="13" response="01100000000000000000001100" foes="01100001000000000000001100" cont="1"/>
        <request index="14" response="01010010000001011100011100" foes="01010011000001111100011100" cont="1"/>
        <request index="15" response="01001110000001010001110000" foes="01001111000001110011111100" cont="0"/>
        <request index="16" response="11000110000001000001000011" foes="11000111000001100011000011" cont="1"/>
        <request index="17" response="11000000000000000010000010" foes="11000000000001000010000010" cont="1"/>
        <request index="18" response="10100000011110000000001110" foes="10100000011111000010001110" cont="0"/>
        <request index="19" response="10010000011100111110011110" foes="10010000011100111110011110" cont="1"/>
        <request index="20" response="10001000011000110001111110" foes="10001000011000110001111110" cont="1"/>
        <request index="21" response="00000000000000000000000000" foes="00000100001000010000111111" cont="0"/>
        <request index="22" response="00000000000000000000000000" foes="00000010000100001111110000" cont="0"/>
        <request index="23" response="00000000000000000000000000" foes="00000001000011111100001100" cont="0"/>
        <request index="24" response="00000000000000000000000000" foes="00000000111111000010000010" cont="0"/>
        <request index="25" response="00000000000000000000000000" foes="00000111110000100001000001" cont="0"/>
    </junction>
    <junction id="101" type="traffic_light" x="256.48" y="997.06" incLanes="-238_0 -238_1 -238_2 102_0 102_1 -240_0 -240_1 -246_0 -246_1 -246_2 :101_w1_0 :101_w2_0 :101_w3_0 :101_w0_0" intLanes=":101_0_0 :101_0_1 :101_13_0 :101_14_0 :101_15_0 :101_16_0 :101_17_0 :101_18_0 :101_8_0 :101_19_0 :101_20_0 :101_21_0 :101_12_0 :101_c0_0 :101_c1_0 :101_c2_0 :101_c3_0" shape="252.61,1008.49 264.89,1002.66 265.01,1001.54 265.59,1001.04 266.51,1000.58 267.77,1000.16 269.38,999.79 266.72,986.45 265.69,986.45 265.39,986.26 265.22,985.94 265.19,985.49 265.30,984.92 255.29,982.10 254.60,983.79 254.19,984.26 253.74,984.50 253.26,984.48 252.73,984.22 243.14,998.02 245.65,999.75 247.50,1001.11 248.91,1002.38 250.10,1003.84 251.26,1005.78">
        <request index="0"  response="10010000000000000" foes="10010001000100000" cont="0"/>
        <request index="1"  response="10010001000100000" foes="10010001000100000" cont="0"/>
        <request index="2"  response="01011111001100000" foes="01011111001100000" cont="1"/>
        <request index="3"  response="00111100001100000" foes="00111100101100000" cont="1"/>
        <request index="4"  response="00111000100000000" foes="00111000100000000" cont="1"/>
        <request index="5"  response="10101001100001111" foes="10101001100001111" cont="1"/>
        <request index="6"  response="01100111100001100" foes="01100111100001100" cont="1"/>
        <request index="7"  response="01100000000000000" foes="01100000000000000" cont="1"/>
        <request index="8"  response="01011100001111000" foes="01011100001111000" cont="0"/>
        <request index="9"  response="11001100001100111" foes="11001100001100111" cont="1"/>
        <request index="10" response="11000000001000000" foes="11000000001000100" cont="1"/>
        <request index="11" response="10100001001000000" foes="10100001101001100" cont="1"/>
        <request index="12" response="10010001000110000" foes="10010001100111100" cont="0"/>
        <request index="13" response="00000000000000000" foes="00001000100011111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111000" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000100" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000100011" cont="0"/>
    </junction>
    <junction id="109" type="traffic_light" x="614.95" y="1106.09" incLanes="-248_0 -248_1 -248_2 234_0 234_1 110_0 110_1 110_2 :109_w1_0 :109_w2_0 :109_w0_0" intLanes=":109_0_0 :109_6_0 :109_7_0 :109_8_0 :109_9_0 :109_5_0 :109_c0_0 :109_c1_0 :109_c2_0" shape="610.50,1115.05 622.19,1108.10 622.13,1106.46 622.56,1105.26 623.30,1103.81 624.35,1102.12 625.70,1100.17 617.30,1094.04 616.00,1094.33 614.95,1093.88 613.65,1093.03 612.09,1091.79 610.28,1090.15 600.95,1100.06 603.59,1102.75 605.30,1104.95 606.45,1106.97 607.45,1109.12 608.67,1111.71">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="115" type="priority" x="1048.54" y="583.12" incLanes="-250_0 -250_1 -258_0 -258_1 116_0 116_1 :115_w1_0 :115_w2_0 :115_w0_0" intLanes=":115_6_0 :115_7_0 :115_2_0 :115_3_0 :115_8_0 :115_5_0 :115_c0_0 :115_c1_0 :115_c2_0" shape="1054.65,590.59 1057.88,580.71 1055.59,579.79 1054.79,579.32 1054.22,578.84 1053.88,578.35 1053.77,577.86 1040.17,577.79 1040.01,580.14 1039.83,581.04 1039.57,581.76 1039.24,582.28 1038.84,582.62 1045.52,594.47 1047.91,593.15 1049.96,592.11 1051.65,591.33 1053.00,590.81 1054.00,590.57">
        <request index="0" response="100000000" foes="101000000" cont="1"/>
        <request index="1" response="010100000" foes="011101000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100010" foes="110100010" cont="0"/>
        <request index="4" response="010000000" foes="110000000" cont="1"/>
        <request index="5" response="001000000" foes="101001110" cont="0"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="2" type="traffic_light" x="600.21" y="582.91" incLanes="3_0 3_1 3_2 -25_0 -25_1 -23_0 -23_1 -23_2 -41_0 -41_1 :2_w1_0 :2_w2_0 :2_w3_0 :2_w0_0" intLanes=":2_15_0 :2_1_0 :2_1_1 :2_16_0 :2_17_0 :2_5_0 :2_5_1 :2_18_0 :2_19_0 :2_9_0 :2_20_0 :2_21_0 :2_12_0 :2_12_1 :2_22_0 :2_c0_0 :2_c1_0 :2_c2_0 :2_c3_0" shape="601.65,593.92 609.14,582.57 608.58,580.88 608.88,579.42 609.56,577.56 610.63,575.29 612.09,572.61 600.28,565.86 599.59,566.65 599.23,566.76 598.86,566.69 598.48,566.44 598.09,565.99 584.61,576.03 586.16,578.19 587.32,580.03 588.10,581.54 588.48,582.71 588.49,583.55 588.11,584.05 595.06,595.74 597.98,594.24 599.16,593.83 600.17,593.63 601.00,593.67">
        <request index="0"  response="1001000000000000000" foes="1001000000001100000" cont="1"/>
        <request index="1"  response="0101100100000000000" foes="0101111110011100000" cont="0"/>
        <request index="2"  response="0101100000010000000" foes="0101111110011100000" cont="0"/>
        <request index="3"  response="0011100001010000000" foes="0011111001011100000" cont="1"/>
        <request index="4"  response="0011000001000000000" foes="0011100001000000000" cont="1"/>
        <request index="5"  response="1010000011000001111" foes="1010100011000001111" cont="0"/>
        <request index="6"  response="1010000011000001111" foes="1010100011000001111" cont="0"/>
        <request index="7"  response="0110011011000001110" foes="0110011011000001110" cont="1"/>
        <request index="8"  response="0110000000000000000" foes="0110011000000000000" cont="1"/>
        <request index="9"  response="0101100000010010000" foes="0101111000011111000" cont="0"/>
        <request index="10" response="1100100000010000110" foes="1100111000011100110" cont="1"/>
        <request index="11" response="1100000000000000110" foes="1100000000000000110" cont="1"/>
        <request index="12" response="1010000011100001110" foes="1010000011110001110" cont="0"/>
        <request index="13" response="1010000011100001110" foes="1010000011110001110" cont="0"/>
        <request index="14" response="1001000011001111110" foes="1001000011001111110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100001000011111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000011000111111000" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000000111110000110" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111110001100001" cont="0"/>
    </junction>
    <junction id="20" type="priority" x="914.10" y="757.56" incLanes="-61_0 -61_1 21_0 21_1 21_2 -57_0 -57_1 :20_w1_0 :20_w2_0 :20_w0_0" intLanes=":20_0_0 :20_0_1 :20_2_0 :20_3_0 :20_3_1 :20_8_0 :20_6_0 :20_7_0 :20_c0_0 :20_c1_0 :20_c2_0" shape="919.76,761.77 917.20,748.41 914.50,748.70 912.54,748.41 910.95,747.68 909.41,746.61 907.57,745.32 905.09,743.94 897.84,759.09 898.65,759.68 898.76,759.99 898.68,760.31 898.39,760.63 897.92,760.96 904.76,772.72 908.02,770.40 910.19,768.19 911.85,766.15 913.60,764.35 916.04,762.86">
        <request index="0"  response="00000000000" foes="10100100000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100100000" cont="0"/>
        <request index="2"  response="00000000000" foes="01110100000" cont="0"/>
        <request index="3"  response="00000000000" foes="01110000000" cont="0"/>
        <request index="4"  response="00000000000" foes="01110000000" cont="0"/>
        <request index="5"  response="10000000111" foes="11010000111" cont="1"/>
        <request index="6"  response="01000000000" foes="11000000000" cont="0"/>
        <request index="7"  response="00000111100" foes="10100111100" cont="0"/>
        <request index="8"  response="00010011111" foes="00010011111" cont="0"/>
        <request index="9"  response="00000111100" foes="00001111100" cont="0"/>
        <request index="10" response="00011000011" foes="00011100011" cont="0"/>
    </junction>
    <junction id="22" type="traffic_light" x="539.71" y="501.63" incLanes="23_0 23_1 23_2 91_0 91_1 65_0 65_1 65_2 :22_w1_0 :22_w2_0 :22_w0_0" intLanes=":22_6_0 :22_7_0 :22_8_0 :22_9_0 :22_10_0 :22_11_0 :22_c0_0 :22_c1_0 :22_c2_0" shape="542.70,519.71 556.18,509.68 552.04,505.15 547.37,501.96 542.15,500.11 536.41,499.60 530.12,500.42 523.30,502.58 527.15,512.24 528.05,512.46 528.24,513.11 528.26,514.12 528.11,515.49 527.79,517.22 541.09,520.07 541.45,519.16 541.70,519.00 541.99,519.04 542.32,519.28">
        <request index="0" response="101000000" foes="101001000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011000000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001010" foes="101001010" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="222" type="priority" x="643.35" y="320.82" incLanes="223_0 223_1 -267_0 -267_1 -267_2 -265_0 -265_1 :222_w1_0 :222_w2_0 :222_w0_0" intLanes=":222_7_0 :222_1_0 :222_2_0 :222_2_1 :222_8_0 :222_5_0 :222_6_0 :222_c0_0 :222_c1_0 :222_c2_0" shape="639.85,330.86 653.24,328.48 652.72,325.63 652.33,323.51 652.03,321.76 651.80,320.01 651.59,317.87 651.38,314.98 637.81,315.87 637.31,317.30 636.61,318.09 635.61,318.93 634.31,319.82 632.72,320.76 637.75,329.86 638.76,329.54 639.15,329.62 639.46,329.87 639.69,330.28">
        <request index="0" response="1000000000" foes="1010010000" cont="1"/>
        <request index="1" response="0000000000" foes="0111110000" cont="0"/>
        <request index="2" response="0000000000" foes="0111000000" cont="0"/>
        <request index="3" response="0000000000" foes="0111000000" cont="0"/>
        <request index="4" response="1000000011" foes="1101000011" cont="1"/>
        <request index="5" response="0100000010" foes="1100000010" cont="0"/>
        <request index="6" response="0010011110" foes="1010011110" cont="0"/>
        <request index="7" response="0000001111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011110" foes="0000111110" cont="0"/>
        <request index="9" response="0001100000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="225" type="priority" x="472.77" y="415.12" incLanes="265_0 265_1 -276_0 -276_1 -276_2 226_0 226_1 :225_w1_0 :225_w2_0 :225_w0_0" intLanes=":225_0_0 :225_0_1 :225_2_0 :225_7_0 :225_4_0 :225_5_0 :225_6_0 :225_c0_0 :225_c1_0 :225_c2_0" shape="485.26,414.15 480.23,405.05 479.19,405.38 478.75,405.31 478.38,405.07 478.07,404.68 477.82,404.13 464.99,408.63 465.04,409.97 464.71,410.50 464.14,410.92 463.33,411.25 462.28,411.48 464.36,424.92 469.23,423.90 472.66,422.60 475.31,421.00 477.85,419.07 480.95,416.80">
        <request index="0" response="0000010000" foes="1010010000" cont="0"/>
        <request index="1" response="0000010000" foes="1010010000" cont="0"/>
        <request index="2" response="0101110000" foes="0111110000" cont="0"/>
        <request index="3" response="0010000000" foes="0111000000" cont="1"/>
        <request index="4" response="1000000000" foes="1101000111" cont="0"/>
        <request index="5" response="0100000000" foes="1100000100" cont="0"/>
        <request index="6" response="0000011000" foes="1010011100" cont="0"/>
        <request index="7" response="0001000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011000" foes="0000111100" cont="0"/>
        <request index="9" response="0001100011" foes="0001110011" cont="0"/>
    </junction>
    <junction id="229" type="traffic_light" x="216.15" y="582.16" incLanes="-332_0 -332_1 230_0 230_1 -278_0 -278_1 -284_0 -284_1 -292_0 -292_1 :229_w1_0 :229_w2_0 :229_w3_0 :229_w4_0 :229_w0_0" intLanes=":229_21_0 :229_22_0 :229_2_0 :229_2_1 :229_23_0 :229_24_0 :229_25_0 :229_7_0 :229_26_0 :229_27_0 :229_10_0 :229_28_0 :229_29_0 :229_30_0 :229_14_0 :229_31_0 :229_32_0 :229_33_0 :229_34_0 :229_19_0 :229_35_0 :229_c0_0 :229_c1_0 :229_c2_0 :229_c3_0 :229_c4_0" shape="221.69,595.92 229.36,588.90 227.48,586.72 226.06,584.81 225.09,583.15 224.57,581.75 224.51,580.61 224.91,579.73 216.90,573.10 215.56,573.38 214.53,572.97 213.25,572.18 211.73,571.02 209.97,569.49 200.81,579.54 201.41,580.35 201.43,580.69 201.27,580.99 200.91,581.25 200.37,581.46 203.35,591.42 205.47,590.96 207.17,590.95 208.45,591.41 209.32,592.33 209.77,593.72 209.81,595.56 220.17,596.43 220.41,595.49 220.63,595.31 220.92,595.32 221.27,595.52">
        <request index="0"  response="10001000010000000001000000" foes="10001000010000100001000000" cont="1"/>
        <request index="1"  response="01001101110000000001000000" foes="01001111110001100011000000" cont="1"/>
        <request index="2"  response="00101101001010000001000000" foes="00101111001111100111000000" cont="0"/>
        <request index="3"  response="00101100001000000101000000" foes="00101111001111100111000000" cont="0"/>
        <request index="4"  response="00011100001000011101000000" foes="00011110001100011111000000" cont="1"/>
        <request index="5"  response="00011100000000010000000000" foes="00011100001000010000000000" cont="1"/>
        <request index="6"  response="10010100000000110000011111" foes="10010100011000110000011111" cont="1"/>
        <request index="7"  response="01010011100001110000011110" foes="01010011111001110000011110" cont="0"/>
        <request index="8"  response="00110010000101110000011100" foes="00110010000101110000011100" cont="1"/>
        <request index="9"  response="00110000000000000000000000" foes="00110010000100000000010000" cont="1"/>
        <request index="10" response="00101100001000000101100000" foes="00101110001100000111110000" cont="0"/>
        <request index="11" response="10100100011000000101001111" foes="10100110011100000111001111" cont="1"/>
        <request index="12" response="01100001111000000100001110" foes="01100001111100000110001110" cont="1"/>
        <request index="13" response="01100001000000000000001100" foes="01100001000000000000001100" cont="1"/>
        <request index="14" response="01010001000001111000011100" foes="01010011000001111100011100" cont="0"/>
        <request index="15" response="01001111000001110011111100" foes="01001111000001110011111100" cont="1"/>
        <request index="16" response="11000111000001100011000011" foes="11000111000001100011000011" cont="1"/>
        <request index="17" response="11000000000001000010000010" foes="11000000000001000010000010" cont="1"/>
        <request index="18" response="10100000011111000010001110" foes="10100000011111000010001110" cont="1"/>
        <request index="19" response="10010000011100111100011110" foes="10010000011100111110011110" cont="0"/>
        <request index="20" response="10001000011000110001111110" foes="10001000011000110001111110" cont="1"/>
        <request index="21" response="00000000000000000000000000" foes="00000100001000010000111111" cont="0"/>
        <request index="22" response="00000000000000000000000000" foes="00000010000100001111110000" cont="0"/>
        <request index="23" response="00000000000000000000000000" foes="00000001000011111100001100" cont="0"/>
        <request index="24" response="00000000000000000000000000" foes="00000000111111000010000010" cont="0"/>
        <request index="25" response="00000000000000000000000000" foes="00000111110000100001000001" cont="0"/>
    </junction>
    <junction id="231" type="traffic_light" x="336.88" y="251.28" incLanes="232_0 232_1 232_2 -334_0 -334_1 -334_2 -336_0 -336_1 -336_2 :231_w1_0 :231_w2_0 :231_w0_0" intLanes=":231_6_0 :231_1_0 :231_2_0 :231_7_0 :231_8_0 :231_9_0 :231_c0_0 :231_c1_0 :231_c2_0" shape="328.48,258.78 342.08,258.78 342.19,253.09 342.39,248.85 342.47,245.34 342.24,241.88 341.51,237.77 340.05,232.30 327.01,236.14 327.12,237.12 326.97,237.38 326.69,237.49 326.28,237.45 325.74,237.26 319.02,252.66 321.91,253.98 324.28,255.17 326.12,256.25 327.43,257.21 328.22,258.06">
        <request index="0" response="101000000" foes="101000000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="0"/>
        <request index="2" response="011100000" foes="011100000" cont="0"/>
        <request index="3" response="110100010" foes="110100010" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="235" type="traffic_light" x="867.57" y="1009.63" incLanes="-340_0 -340_1 -340_2 264_0 264_1 236_0 236_1 236_2 :235_w1_0 :235_w2_0 :235_w0_0" intLanes=":235_0_0 :235_7_0 :235_8_0 :235_9_0 :235_10_0 :235_5_0 :235_5_1 :235_c0_0 :235_c1_0 :235_c2_0" shape="861.91,1016.56 876.37,1008.01 876.04,1007.15 876.00,1006.72 876.05,1006.30 876.19,1005.88 876.41,1005.45 864.96,998.12 864.30,998.81 863.91,999.00 863.47,999.08 863.00,999.05 862.49,998.91 857.93,1011.72 859.92,1012.85 860.43,1013.53 860.83,1014.34 861.27,1015.34">
        <request index="0" response="1010001000" foes="1010001000" cont="0"/>
        <request index="1" response="0111101000" foes="0111101000" cont="1"/>
        <request index="2" response="0111100000" foes="0111100000" cont="1"/>
        <request index="3" response="1101100011" foes="1101100011" cont="1"/>
        <request index="4" response="1100000000" foes="1100000000" cont="1"/>
        <request index="5" response="1010001100" foes="1010001110" cont="0"/>
        <request index="6" response="1010001000" foes="1010001110" cont="0"/>
        <request index="7" response="0000000000" foes="0001100111" cont="0"/>
        <request index="8" response="0000000000" foes="0000011110" cont="0"/>
        <request index="9" response="0000000000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="237" type="priority" x="306.20" y="1101.86" incLanes="-344_0 -344_1 238_0 238_1 -342_0 -342_1 -342_2 :237_w1_0 :237_w2_0 :237_w0_0" intLanes=":237_0_0 :237_1_0 :237_2_0 :237_3_0 :237_7_0 :237_5_0 :237_5_1 :237_c0_0 :237_c1_0 :237_c2_0" shape="313.34,1108.54 315.92,1095.19 313.50,1094.68 311.49,1094.19 309.87,1093.71 308.65,1093.23 307.84,1092.77 307.42,1092.31 295.14,1098.14 295.73,1099.73 295.84,1100.41 295.84,1101.01 295.71,1101.52 295.46,1101.96 308.70,1112.30 310.62,1110.08 311.44,1109.34 312.17,1108.83 312.80,1108.56">
        <request index="0" response="1000000000" foes="1010000000" cont="0"/>
        <request index="1" response="0101100000" foes="0111101000" cont="0"/>
        <request index="2" response="0011100000" foes="0111100000" cont="0"/>
        <request index="3" response="1001100010" foes="1101100010" cont="0"/>
        <request index="4" response="0100000000" foes="1100000000" cont="1"/>
        <request index="5" response="0010000000" foes="1010001110" cont="0"/>
        <request index="6" response="0010000000" foes="1010001110" cont="0"/>
        <request index="7" response="0000000011" foes="0001100111" cont="0"/>
        <request index="8" response="0000001100" foes="0000011110" cont="0"/>
        <request index="9" response="0001110000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="239" type="dead_end" x="286.90" y="889.04" incLanes="240_0 240_1" intLanes="" shape="286.90,889.04 281.89,887.63 286.90,889.04"/>
    <junction id="24" type="traffic_light" x="668.61" y="463.21" incLanes="42_0 42_1 -223_0 -223_1 -223_2 25_0 25_1 25_2 :24_w1_0 :24_w2_0 :24_w0_0" intLanes=":24_6_0 :24_7_0 :24_8_0 :24_3_0 :24_4_0 :24_9_0 :24_c0_0 :24_c1_0 :24_c2_0" shape="673.85,471.53 678.39,462.17 677.36,460.84 676.85,459.56 676.35,457.87 675.86,455.77 675.38,453.26 661.98,455.63 662.17,457.71 661.90,459.22 661.27,460.42 660.36,461.57 659.25,462.93 658.04,464.77 669.85,471.52 670.68,470.85 671.28,470.77 672.01,470.85 672.87,471.11">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="245" type="priority" x="107.37" y="893.45" incLanes="246_0 246_1 246_2 -346_0 -346_1 -346_2 :245_w1_0" intLanes=":245_0_0 :245_3_0 :245_3_1 :245_c0_0" shape="111.94,906.86 121.53,893.06 120.76,892.26 120.63,891.83 120.66,891.38 120.85,890.91 121.21,890.42 110.98,881.45 107.26,886.42 105.10,891.10 104.48,895.49 105.42,899.57 107.90,903.36">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="247" type="traffic_light" x="712.94" y="1271.05" incLanes="-349_0 -349_1 -353_0 -353_1 248_0 248_1 -377_0 -377_1 -377_2 :247_w1_0 :247_w2_0 :247_w3_0 :247_w0_0" intLanes=":247_15_0 :247_1_0 :247_1_1 :247_16_0 :247_17_0 :247_5_0 :247_5_1 :247_18_0 :247_19_0 :247_9_0 :247_9_1 :247_20_0 :247_21_0 :247_13_0 :247_22_0 :247_c0_0 :247_c1_0 :247_c2_0 :247_c3_0" shape="710.36,1284.24 723.68,1281.48 723.67,1280.45 723.86,1280.15 724.17,1279.99 724.62,1279.96 725.19,1280.08 728.13,1270.11 723.11,1268.50 719.43,1266.90 716.65,1265.03 714.32,1262.57 712.01,1259.22 709.26,1254.67 697.57,1261.62 697.91,1262.58 697.83,1262.93 697.59,1263.19 697.17,1263.36 696.59,1263.44 697.41,1280.22 701.10,1280.17 704.18,1280.40 706.65,1280.93 708.50,1281.74 709.74,1282.85">
        <request index="0"  response="1001000000001100000" foes="1001000000001100000" cont="1"/>
        <request index="1"  response="0101111000011100000" foes="0101111100011100000" cont="0"/>
        <request index="2"  response="0101111000011100000" foes="0101111100011100000" cont="0"/>
        <request index="3"  response="0011110011111100000" foes="0011110011111100000" cont="1"/>
        <request index="4"  response="0011000000000000000" foes="0011000011000000000" cont="1"/>
        <request index="5"  response="1010000000000001001" foes="1010100111000001111" cont="0"/>
        <request index="6"  response="1010000100000001000" foes="1010100111000001111" cont="0"/>
        <request index="7"  response="0110010100000001000" foes="0110010111000001110" cont="1"/>
        <request index="8"  response="0110010000000000000" foes="0110010000000001000" cont="1"/>
        <request index="9"  response="0101110000011110000" foes="0101110000011111000" cont="0"/>
        <request index="10" response="0101110000011110000" foes="0101110000011111000" cont="0"/>
        <request index="11" response="1100110000011100110" foes="1100110000011100110" cont="1"/>
        <request index="12" response="1100000000000000000" foes="1100000000000000110" cont="1"/>
        <request index="13" response="1010000100100001000" foes="1010000111110001110" cont="0"/>
        <request index="14" response="1001000100001101000" foes="1001000111001101110" cont="1"/>
        <request index="15" response="0000000000000000000" foes="0000100011000011111" cont="0"/>
        <request index="16" response="0000000000000000000" foes="0000010000111111000" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000001111110000110" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000111100001100001" cont="0"/>
    </junction>
    <junction id="249" type="priority" x="1210.85" y="636.27" incLanes="-390_0 -390_1 -382_0 -382_1 250_0 250_1 -378_0 -378_1 :249_w1_0 :249_w2_0 :249_w3_0 :249_w0_0" intLanes=":249_0_0 :249_1_0 :249_2_0 :249_13_0 :249_4_0 :249_14_0 :249_6_0 :249_7_0 :249_7_1 :249_9_0 :249_15_0 :249_11_0 :249_16_0 :249_c0_0 :249_c1_0 :249_c2_0 :249_c3_0" shape="1214.96,650.50 1225.87,642.38 1224.11,639.92 1222.75,637.82 1221.80,636.08 1221.25,634.70 1221.11,633.69 1221.38,633.03 1213.99,625.71 1212.46,627.08 1210.93,628.11 1209.39,628.79 1207.85,629.14 1206.31,629.14 1204.75,628.80 1201.52,638.69 1202.28,639.60 1202.28,640.43 1202.03,641.51 1201.53,642.84 1200.77,644.41 1212.85,650.67 1213.49,649.86 1213.84,649.74 1214.20,649.81 1214.57,650.06">
        <request index="0"  response="10000000000000000" foes="10010000000000000" cont="0"/>
        <request index="1"  response="00001110000110000" foes="01011111000110000" cont="0"/>
        <request index="2"  response="00101100111110000" foes="00111100111110000" cont="0"/>
        <request index="3"  response="00010000000000000" foes="00110000110000000" cont="1"/>
        <request index="4"  response="00000000000000000" foes="10101001110000110" cont="0"/>
        <request index="5"  response="01000110000000000" foes="01100111110000110" cont="1"/>
        <request index="6"  response="00100100000000000" foes="01100100000000100" cont="0"/>
        <request index="7"  response="00001100000111000" foes="01011100000111100" cont="0"/>
        <request index="8"  response="00001100000111000" foes="01011100000111100" cont="0"/>
        <request index="9"  response="10001100000110010" foes="11001100000110010" cont="0"/>
        <request index="10" response="01000000000000000" foes="11000000000100010" cont="1"/>
        <request index="11" response="00000000000000000" foes="10100001111100110" cont="0"/>
        <request index="12" response="00010000000010000" foes="10010001110010110" cont="1"/>
        <request index="13" response="00000000110000111" foes="00001000110001111" cont="0"/>
        <request index="14" response="00000100000111000" foes="00000100001111100" cont="0"/>
        <request index="15" response="00000001111000010" foes="00000011111100010" cont="0"/>
        <request index="16" response="00001110000010000" foes="00001111000010001" cont="0"/>
    </junction>
    <junction id="257" type="traffic_light" x="1049.43" y="416.43" incLanes="-392_0 -392_1 -392_2 -416_0 -416_1 -416_2 337_0 337_1 258_0 258_1 258_2 :257_w1_0 :257_w2_0 :257_w3_0 :257_w0_0" intLanes=":257_14_0 :257_1_0 :257_1_1 :257_15_0 :257_16_0 :257_5_0 :257_17_0 :257_18_0 :257_8_0 :257_19_0 :257_20_0 :257_11_0 :257_11_1 :257_21_0 :257_c0_0 :257_c1_0 :257_c2_0 :257_c3_0" shape="1062.18,423.66 1060.91,410.12 1059.83,410.01 1059.49,409.77 1059.28,409.41 1059.19,408.94 1059.23,408.34 1042.64,405.69 1041.73,409.01 1041.07,410.19 1040.28,411.05 1039.34,411.59 1038.27,411.81 1038.99,425.39 1040.09,425.55 1040.48,425.81 1040.76,426.18 1040.92,426.68 1040.97,427.28 1054.57,427.36 1055.42,425.62 1056.48,424.95 1057.96,424.39 1059.86,423.97">
        <request index="0"  response="100100000000100000" foes="100100001000100000" cont="1"/>
        <request index="1"  response="010111110001100000" foes="010111111001100000" cont="0"/>
        <request index="2"  response="010111110001100000" foes="010111111001100000" cont="0"/>
        <request index="3"  response="001111100101100000" foes="001111100101100000" cont="1"/>
        <request index="4"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="5"  response="101000001000001001" foes="101010001100001111" cont="0"/>
        <request index="6"  response="011001101000001000" foes="011001101100001110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001110000" foes="010111100001111000" cont="0"/>
        <request index="9"  response="110011100001100111" foes="110011100001100111" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000000000110" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111001110" cont="0"/>
        <request index="12" response="101000001000001000" foes="101000001111001110" cont="0"/>
        <request index="13" response="100100001000111000" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000100001" cont="0"/>
    </junction>
    <junction id="261" type="traffic_light" x="1142.53" y="938.62" incLanes="-418_0 -418_1 -418_2 262_0 262_1 -424_0 -424_1 -424_2 :261_w1_0 :261_w2_0 :261_w0_0" intLanes=":261_9_0 :261_1_0 :261_1_1 :261_3_0 :261_3_1 :261_10_0 :261_6_0 :261_6_1 :261_11_0 :261_c0_0 :261_c1_0 :261_c2_0" shape="1144.64,953.42 1157.07,942.11 1154.13,939.24 1151.64,937.25 1149.55,935.62 1147.79,933.81 1146.30,931.28 1145.03,927.50 1131.86,930.90 1132.73,934.76 1133.05,937.70 1132.87,940.17 1132.24,942.62 1131.20,945.49 1129.81,949.25 1142.62,953.82 1143.15,952.94 1143.46,952.78 1143.82,952.81 1144.21,953.02">
        <request index="0"  response="101000000000" foes="101000100000" cont="1"/>
        <request index="1"  response="011100000000" foes="011111100000" cont="0"/>
        <request index="2"  response="011100000000" foes="011111100000" cont="0"/>
        <request index="3"  response="011000000000" foes="011100000000" cont="0"/>
        <request index="4"  response="011100000000" foes="011100000000" cont="0"/>
        <request index="5"  response="110100000111" foes="110100000111" cont="1"/>
        <request index="6"  response="110000000110" foes="110000000110" cont="0"/>
        <request index="7"  response="110000000110" foes="110000000110" cont="0"/>
        <request index="8"  response="101000111110" foes="101000111110" cont="1"/>
        <request index="9"  response="000000000000" foes="000100011111" cont="0"/>
        <request index="10" response="000000000000" foes="000011111110" cont="0"/>
        <request index="11" response="000000000000" foes="000111100001" cont="0"/>
    </junction>
    <junction id="266" type="traffic_light" x="632.59" y="157.13" incLanes="267_0 267_1 -447_0 -447_1 -447_2 -429_0 -429_1 -431_0 -431_1 :266_w1_0 :266_w2_0 :266_w3_0 :266_w0_0" intLanes=":266_16_0 :266_1_0 :266_1_1 :266_17_0 :266_18_0 :266_5_0 :266_5_1 :266_19_0 :266_20_0 :266_9_0 :266_9_1 :266_21_0 :266_22_0 :266_13_0 :266_13_1 :266_23_0 :266_c0_0 :266_c1_0 :266_c2_0 :266_c3_0" shape="628.25,170.38 641.82,169.49 641.60,165.75 641.58,162.89 641.91,160.54 642.72,158.33 644.14,155.89 646.31,152.87 632.88,142.77 632.11,143.46 631.74,143.53 631.39,143.40 631.06,143.10 630.74,142.60 618.74,149.00 619.83,151.17 620.61,152.99 621.09,154.47 621.25,155.60 621.11,156.39 620.65,156.84 626.28,169.22 627.32,168.98 627.69,169.09 627.97,169.37 628.16,169.80">
        <request index="0"  response="10010000000001100000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111110011011100000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000000000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000000000001001" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000100000001000" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110100000001000" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100110000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001110000011100110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000000" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000100100000000" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000100000001000" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000100001101000" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="275" type="dead_end" x="405.12" y="222.10" incLanes="276_0 276_1" intLanes="" shape="405.12,222.10 400.21,223.82 405.12,222.10"/>
    <junction id="277" type="traffic_light" x="113.35" y="488.44" incLanes="278_0 278_1 278_2 -452_0 -452_1 -450_0 -450_1 -450_2 :277_w1_0 :277_w2_0 :277_w0_0" intLanes=":277_8_0 :277_1_0 :277_1_1 :277_3_0 :277_9_0 :277_10_0 :277_10_1 :277_11_0 :277_c0_0 :277_c1_0 :277_c2_0" shape="116.30,502.49 125.46,492.44 121.16,488.66 117.69,486.07 114.48,484.42 110.98,483.44 106.65,482.89 100.92,482.50 100.12,496.08 101.14,496.45 101.40,496.86 101.51,497.42 101.46,498.13 101.24,498.99 114.22,503.06 114.72,502.15 115.04,501.96 115.41,501.96 115.83,502.14">
        <request index="0"  response="10100000000" foes="10100010000" cont="1"/>
        <request index="1"  response="01111100000" foes="01111110000" cont="0"/>
        <request index="2"  response="01111000000" foes="01111110000" cont="0"/>
        <request index="3"  response="01110000000" foes="01110000000" cont="0"/>
        <request index="4"  response="11010000111" foes="11010000111" cont="1"/>
        <request index="5"  response="11000000110" foes="11000000110" cont="1"/>
        <request index="6"  response="11000000110" foes="11000000110" cont="1"/>
        <request index="7"  response="10100011110" foes="10100011110" cont="1"/>
        <request index="8"  response="00000000000" foes="00010001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011110001" cont="0"/>
    </junction>
    <junction id="283" type="priority" x="70.33" y="625.83" incLanes="284_0 284_1 450_0 450_1 :283_w1_0" intLanes=":283_0_0 :283_0_1 :283_3_0 :283_c0_0" shape="83.12,627.43 80.13,617.47 79.14,617.57 78.85,617.42 78.70,617.13 78.69,616.70 78.82,616.13 65.84,612.07 64.35,618.79 64.60,623.85 66.61,627.24 70.36,628.97 75.87,629.03">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="291" type="priority" x="198.77" y="789.27" incLanes="292_0 292_1 346_0 346_1 :291_w1_0" intLanes=":291_0_0 :291_0_1 :291_2_0 :291_c0_0" shape="204.22,786.50 193.86,785.63 193.72,786.71 193.61,787.08 193.42,787.42 193.14,787.79 192.74,788.26 202.97,797.22 204.26,795.40 204.77,793.84 204.76,792.36 204.49,790.77 204.22,788.88">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0111" foes="0111" cont="0"/>
    </junction>
    <junction id="331" type="dead_end" x="301.20" y="675.13" incLanes="332_0 332_1" intLanes="" shape="301.20,675.13 305.04,671.62 301.20,675.13"/>
    <junction id="333" type="dead_end" x="285.19" y="75.54" incLanes="334_0 334_1" intLanes="" shape="285.19,75.54 280.20,77.01 285.19,75.54"/>
    <junction id="335" type="dead_end" x="199.18" y="191.26" incLanes="336_0 336_1 336_2" intLanes="" shape="199.18,191.26 195.82,198.96 199.18,191.26"/>
    <junction id="339" type="dead_end" x="922.99" y="1103.29" incLanes="340_0 340_1 340_2" intLanes="" shape="922.99,1103.29 930.22,1099.01 922.99,1103.29"/>
    <junction id="341" type="dead_end" x="240.77" y="1185.55" incLanes="342_0 342_1 342_2" intLanes="" shape="240.77,1185.55 247.39,1190.72 240.77,1185.55"/>
    <junction id="343" type="dead_end" x="514.58" y="1142.23" incLanes="344_0 344_1 344_2" intLanes="" shape="514.58,1142.23 516.18,1133.98 514.58,1142.23"/>
    <junction id="348" type="dead_end" x="755.07" y="1474.21" incLanes="349_0 349_1 349_2" intLanes="" shape="755.07,1474.21 763.30,1472.50 755.07,1474.21"/>
    <junction id="352" type="dead_end" x="872.15" y="1317.98" incLanes="353_0 353_1" intLanes="" shape="872.15,1317.98 873.62,1312.99 872.15,1317.98"/>
    <junction id="376" type="dead_end" x="499.78" y="1281.42" incLanes="377_0 377_1 377_2" intLanes="" shape="499.78,1281.42 500.19,1289.81 499.78,1281.42"/>
    <junction id="381" type="dead_end" x="1339.05" y="506.92" incLanes="382_0 382_1" intLanes="" shape="1339.05,506.92 1335.36,503.26 1339.05,506.92"/>
    <junction id="389" type="priority" x="1331.55" y="798.37" incLanes="390_0 390_1 390_2 425_0 425_1 425_2 :389_w1_0" intLanes=":389_0_0 :389_0_1 :389_3_0 :389_c0_0" shape="1329.53,781.60 1318.63,789.72 1319.07,790.64 1319.03,790.98 1318.81,791.25 1318.41,791.45 1317.84,791.56 1319.85,808.24 1327.64,806.59 1332.97,803.83 1335.82,799.95 1336.19,794.95 1334.10,788.83">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="391" type="dead_end" x="1266.10" y="395.99" incLanes="392_0 392_1" intLanes="" shape="1266.10,395.99 1265.61,390.81 1266.10,395.99"/>
    <junction id="40" type="traffic_light" x="511.00" y="635.93" incLanes="-64_0 -64_1 -64_2 41_0 41_1 41_2 -65_0 -65_1 -69_0 -69_1 -69_2 :40_w1_0 :40_w2_0 :40_w3_0 :40_w0_0" intLanes=":40_0_0 :40_13_0 :40_14_0 :40_15_0 :40_16_0 :40_17_0 :40_18_0 :40_19_0 :40_20_0 :40_21_0 :40_22_0 :40_11_0 :40_11_1 :40_c0_0 :40_c1_0 :40_c2_0 :40_c3_0" shape="513.62,650.82 525.76,639.20 525.31,638.21 525.44,637.69 525.80,637.16 526.40,636.61 527.24,636.05 520.29,624.36 519.42,624.52 519.20,624.21 519.11,623.64 519.16,622.81 519.36,621.72 506.06,618.88 505.65,619.82 505.35,620.03 504.99,620.06 504.57,619.91 504.08,619.58 495.55,630.18 499.94,634.00 502.88,637.15 505.04,640.00 507.10,642.97 509.73,646.44">
        <request index="0"  response="10010000100010000" foes="10010000100010000" cont="0"/>
        <request index="1"  response="01011110100110000" foes="01011110100110000" cont="1"/>
        <request index="2"  response="00111110011110000" foes="00111110011110000" cont="1"/>
        <request index="3"  response="00111100000000000" foes="00111100000000000" cont="1"/>
        <request index="4"  response="10101100110000111" foes="10101100110000111" cont="1"/>
        <request index="5"  response="01100010110000110" foes="01100010110000110" cont="1"/>
        <request index="6"  response="01100010000000100" foes="01100010000000100" cont="1"/>
        <request index="7"  response="01011110000110100" foes="01011110000110100" cont="1"/>
        <request index="8"  response="11001110000110011" foes="11001110000110011" cont="1"/>
        <request index="9"  response="11000000000000000" foes="11000000000000000" cont="1"/>
        <request index="10" response="10100000111100110" foes="10100000111100110" cont="1"/>
        <request index="11" response="10010000110011110" foes="10010000110011110" cont="0"/>
        <request index="12" response="10010000110010110" foes="10010000110011110" cont="0"/>
        <request index="13" response="00000000000000000" foes="00001100010001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000010001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000001111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111100010001" cont="0"/>
    </junction>
    <junction id="415" type="dead_end" x="1071.98" y="275.28" incLanes="416_0 416_1 416_2" intLanes="" shape="1071.98,275.28 1063.69,273.95 1071.98,275.28"/>
    <junction id="417" type="dead_end" x="1284.15" y="1094.23" incLanes="418_0 418_1 418_2" intLanes="" shape="1284.15,1094.23 1290.36,1088.58 1284.15,1094.23"/>
    <junction id="423" type="dead_end" x="1078.58" y="1117.72" incLanes="424_0 424_1" intLanes="" shape="1078.58,1117.72 1083.48,1119.47 1078.58,1117.72"/>
    <junction id="428" type="dead_end" x="548.82" y="0.00" incLanes="429_0 429_1 429_2" intLanes="" shape="548.82,-0.00 541.41,3.95 548.82,-0.00"/>
    <junction id="43" type="priority" x="844.47" y="427.16" incLanes="-337_0 -337_1 -337_2 44_0 44_1 44_2 :43_w1_0" intLanes=":43_0_0 :43_0_1 :43_2_0 :43_c0_0" shape="853.23,435.11 852.52,421.53 847.64,422.11 843.54,423.30 840.21,425.09 837.66,427.50 835.89,430.51 834.90,434.13 851.51,436.67 851.80,435.84 852.05,435.54 852.38,435.32 852.77,435.18">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="430" type="dead_end" x="521.60" y="207.54" incLanes="431_0 431_1 431_2" intLanes="" shape="521.60,207.54 525.07,215.19 521.60,207.54"/>
    <junction id="446" type="dead_end" x="741.04" y="12.93" incLanes="447_0 447_1 447_2" intLanes="" shape="741.04,12.93 734.33,7.88 741.04,12.93"/>
    <junction id="45" type="traffic_light" x="722.80" y="958.19" incLanes="-236_0 -236_1 46_0 46_1 74_0 74_1 74_2 -234_0 -234_1 :45_w1_0 :45_w2_0 :45_w3_0 :45_w0_0" intLanes=":45_13_0 :45_1_0 :45_14_0 :45_15_0 :45_16_0 :45_17_0 :45_18_0 :45_7_0 :45_7_1 :45_19_0 :45_20_0 :45_21_0 :45_22_0 :45_c0_0 :45_c1_0 :45_c2_0 :45_c3_0" shape="726.60,965.06 731.15,952.24 728.36,950.37 727.20,948.85 726.20,946.95 725.35,944.66 724.66,941.99 711.36,944.83 711.38,945.86 711.19,946.17 710.87,946.35 710.42,946.39 709.84,946.30 706.54,959.49 708.80,960.11 710.58,960.71 711.88,961.30 712.69,961.88 713.02,962.44 712.87,962.98 721.27,969.11 723.40,966.56 724.33,965.74 725.17,965.21 725.93,964.99">
        <request index="0"  response="10010000000010000" foes="10010001000010000" cont="1"/>
        <request index="1"  response="01011110000110000" foes="01011111000110000" cont="0"/>
        <request index="2"  response="00111100110110000" foes="00111100110110000" cont="1"/>
        <request index="3"  response="00110000110000000" foes="00110000110000000" cont="1"/>
        <request index="4"  response="10100001110000111" foes="10101001110000111" cont="1"/>
        <request index="5"  response="01100111110000110" foes="01100111110000110" cont="1"/>
        <request index="6"  response="01100000000000000" foes="01100000000000000" cont="1"/>
        <request index="7"  response="01010100000111000" foes="01011100000111100" cont="0"/>
        <request index="8"  response="01011100000110000" foes="01011100000111100" cont="0"/>
        <request index="9"  response="11001100000110011" foes="11001100000110011" cont="1"/>
        <request index="10" response="11000000000000010" foes="11000000000100010" cont="1"/>
        <request index="11" response="10100001110000110" foes="10100001110100110" cont="1"/>
        <request index="12" response="10010001110010110" foes="10010001110010110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000110001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000010001" cont="0"/>
    </junction>
    <junction id="451" type="dead_end" x="0.00" y="481.78" incLanes="452_0 452_1 452_2" intLanes="" shape="0.00,481.78 -0.49,490.17 0.00,481.78"/>
    <junction id="47" type="priority" x="798.48" y="824.84" incLanes="-96_0 -96_1 57_0 57_1 57_2 48_0 48_1 :47_w1_0 :47_w2_0 :47_w0_0" intLanes=":47_0_0 :47_1_0 :47_7_0 :47_7_1 :47_4_0 :47_8_0 :47_6_0 :47_c0_0 :47_c1_0 :47_c2_0" shape="811.16,837.45 817.53,825.44 816.74,824.81 816.64,824.48 816.73,824.16 817.01,823.83 817.49,823.50 810.65,811.74 807.56,813.85 805.30,815.81 803.43,817.47 801.46,818.69 798.93,819.33 795.38,819.24 794.16,829.56 798.07,830.23 800.86,831.12 803.04,832.27 807.67,835.42">
        <request index="0" response="0000010000" foes="1010010000" cont="0"/>
        <request index="1" response="0101110000" foes="0111110000" cont="0"/>
        <request index="2" response="0010000000" foes="0111000000" cont="1"/>
        <request index="3" response="0010000000" foes="0111000000" cont="1"/>
        <request index="4" response="0000000000" foes="1101000011" cont="0"/>
        <request index="5" response="0000000000" foes="1100000010" cont="1"/>
        <request index="6" response="0000011100" foes="1010011110" cont="0"/>
        <request index="7" response="0001000011" foes="0001001111" cont="0"/>
        <request index="8" response="0000111100" foes="0000111110" cont="0"/>
        <request index="9" response="0001110001" foes="0001110001" cont="0"/>
    </junction>
    <junction id="51" type="priority" x="603.42" y="732.46" incLanes="52_0 52_1 64_0 64_1 64_2 -97_0 -97_1 :51_w1_0 :51_w2_0 :51_w0_0" intLanes=":51_7_0 :51_1_0 :51_2_0 :51_2_1 :51_8_0 :51_5_0 :51_6_0 :51_c0_0 :51_c1_0 :51_c2_0" shape="605.56,741.40 614.67,731.31 605.30,722.28 593.17,733.90 593.80,734.88 593.90,735.38 593.85,735.88 593.66,736.40 593.32,736.92 601.50,743.33 603.09,741.66 603.80,741.21 604.45,741.02 605.03,741.08">
        <request index="0" response="1000000000" foes="1010010000" cont="1"/>
        <request index="1" response="0000000000" foes="0111010000" cont="0"/>
        <request index="2" response="0000000000" foes="0111000000" cont="0"/>
        <request index="3" response="0000000000" foes="0111000000" cont="0"/>
        <request index="4" response="1000000011" foes="1101000011" cont="1"/>
        <request index="5" response="0100000000" foes="1100000000" cont="0"/>
        <request index="6" response="0010011110" foes="1010011110" cont="0"/>
        <request index="7" response="0000001111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011110" foes="0000111110" cont="0"/>
        <request index="9" response="0001100000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="55" type="traffic_light" x="597.35" y="926.88" incLanes="-74_0 -74_1 56_0 56_1 -78_0 -78_1 -82_0 -82_1 -82_2 :55_w1_0 :55_w2_0 :55_w3_0 :55_w0_0" intLanes=":55_0_0 :55_13_0 :55_14_0 :55_15_0 :55_4_0 :55_16_0 :55_17_0 :55_7_0 :55_18_0 :55_19_0 :55_20_0 :55_11_0 :55_11_1 :55_c0_0 :55_c1_0 :55_c2_0 :55_c3_0" shape="607.49,934.77 610.78,921.57 609.84,921.13 609.64,920.83 609.62,920.46 609.78,920.03 610.11,919.55 602.08,912.94 600.40,914.54 598.62,915.38 596.74,915.46 594.75,914.79 592.66,913.37 590.46,911.19 580.25,920.18 580.77,921.06 580.75,921.41 580.56,921.70 580.18,921.93 579.62,922.10 583.15,938.52 588.30,937.14 592.15,935.74 595.35,934.56 598.54,933.84 602.37,933.83">
        <request index="0"  response="10010000000000000" foes="10010000000000000" cont="0"/>
        <request index="1"  response="01011110100100000" foes="01011110100110000" cont="1"/>
        <request index="2"  response="00111110001100000" foes="00111110011110000" cont="1"/>
        <request index="3"  response="00111100000000000" foes="00111100000000000" cont="1"/>
        <request index="4"  response="10101100100000110" foes="10101100110000110" cont="0"/>
        <request index="5"  response="01100010110000110" foes="01100010110000110" cont="1"/>
        <request index="6"  response="01100010000000100" foes="01100010000000100" cont="1"/>
        <request index="7"  response="01011110000110100" foes="01011110000110100" cont="0"/>
        <request index="8"  response="11001110000110010" foes="11001110000110010" cont="1"/>
        <request index="9"  response="11000000000000000" foes="11000000000000000" cont="1"/>
        <request index="10" response="10100000101100110" foes="10100000111100110" cont="1"/>
        <request index="11" response="10010000100001110" foes="10010000110011110" cont="0"/>
        <request index="12" response="10010000100000110" foes="10010000110011110" cont="0"/>
        <request index="13" response="00000000000000000" foes="00001100010001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000010001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000001111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111100010001" cont="0"/>
    </junction>
    <junction id="6" type="traffic_light" x="827.15" y="540.06" incLanes="-44_0 -44_1 -44_2 -42_0 -42_1 7_0 7_1 7_2 :6_w1_0 :6_w2_0 :6_w0_0" intLanes=":6_0_0 :6_0_1 :6_8_0 :6_9_0 :6_10_0 :6_11_0 :6_6_0 :6_6_1 :6_c0_0 :6_c1_0 :6_c2_0" shape="836.97,531.42 820.37,528.87 820.00,529.87 819.69,530.13 819.30,530.24 818.82,530.19 818.27,529.97 813.73,539.33 815.13,540.25 815.50,540.74 815.66,541.24 815.60,541.76 815.32,542.30 829.08,551.94 831.74,548.05 833.56,545.03 834.77,542.38 835.59,539.57 836.25,536.09">
        <request index="0"  response="10100000000" foes="10100010000" cont="0"/>
        <request index="1"  response="10100010000" foes="10100010000" cont="0"/>
        <request index="2"  response="01111110000" foes="01111110000" cont="1"/>
        <request index="3"  response="01111000000" foes="01111000000" cont="1"/>
        <request index="4"  response="11011000111" foes="11011000111" cont="1"/>
        <request index="5"  response="11000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="10100011000" foes="10100011100" cont="0"/>
        <request index="7"  response="10100010000" foes="10100011100" cont="0"/>
        <request index="8"  response="00000000000" foes="00011001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000000000" foes="00011110011" cont="0"/>
    </junction>
    <junction id="60" type="traffic_light" x="1010.17" y="739.11" incLanes="-86_0 -86_1 -86_2 -84_0 -84_1 -84_2 61_0 61_1 61_2 -88_0 -88_1 :60_w1_0 :60_w2_0 :60_w3_0 :60_w0_0" intLanes=":60_12_0 :60_13_0 :60_2_0 :60_3_0 :60_14_0 :60_15_0 :60_16_0 :60_17_0 :60_18_0 :60_19_0 :60_20_0 :60_21_0 :60_c0_0 :60_c1_0 :60_c2_0 :60_c3_0" shape="1012.29,751.79 1020.98,741.33 1017.04,737.72 1014.47,734.71 1012.61,731.98 1010.82,729.18 1008.42,725.98 1004.77,722.04 995.25,731.75 995.82,732.57 995.82,732.89 995.64,733.16 995.27,733.37 994.71,733.53 997.27,746.88 999.43,746.67 1000.09,746.79 1000.48,747.07 1000.60,747.49 1000.44,748.08 1009.93,752.34 1010.55,751.47 1010.93,751.29 1011.34,751.28 1011.79,751.45">
        <request index="0"  response="1001000100010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111100110000" foes="0101111100110000" cont="1"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0011100010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="1010100110000111" foes="1010100110000111" cont="1"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000100" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111100" foes="0101110000111100" cont="1"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000100010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111100110" foes="1010000111100110" cont="1"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="68" type="priority" x="408.93" y="553.80" incLanes="69_0 69_1 -91_0 -91_1 -93_0 -93_1 :68_w1_0 :68_w2_0 :68_w0_0" intLanes=":68_0_0 :68_0_1 :68_7_0 :68_3_0 :68_4_0 :68_8_0 :68_6_0 :68_c0_0 :68_c1_0 :68_c2_0" shape="415.57,565.82 424.10,555.22 423.44,554.44 423.39,554.10 423.54,553.78 423.87,553.49 424.40,553.23 420.54,543.57 417.57,544.59 414.95,545.13 412.70,545.20 410.81,544.78 409.29,543.89 408.12,542.52 396.52,549.63 399.52,553.98 402.20,556.82 404.84,558.78 407.76,560.51 411.23,562.64">
        <request index="0" response="0000000000" foes="1010010000" cont="0"/>
        <request index="1" response="0000000000" foes="1010010000" cont="0"/>
        <request index="2" response="0101100000" foes="0111110000" cont="1"/>
        <request index="3" response="0010000000" foes="0110000000" cont="0"/>
        <request index="4" response="1001000111" foes="1101000111" cont="0"/>
        <request index="5" response="0100000000" foes="1100000100" cont="1"/>
        <request index="6" response="0000000000" foes="1010010100" cont="0"/>
        <request index="7" response="0001000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000011000" foes="0000111100" cont="0"/>
        <request index="9" response="0001100011" foes="0001110011" cont="0"/>
    </junction>
    <junction id="77" type="priority" x="519.91" y="838.97" incLanes="78_0 78_1 78_2 97_0 97_1 -98_0 -98_1 :77_w1_0 :77_w2_0 :77_w0_0" intLanes=":77_8_0 :77_8_1 :77_2_0 :77_3_0 :77_4_0 :77_4_1 :77_6_0 :77_7_0 :77_c0_0 :77_c1_0 :77_c2_0" shape="522.93,855.10 533.13,846.11 531.19,843.83 529.68,841.86 528.59,840.22 527.94,838.89 527.71,837.89 527.90,837.20 519.72,830.79 516.97,834.38 515.05,837.13 513.62,839.49 512.31,841.93 510.78,844.93 508.67,848.95 520.66,855.37 521.33,854.55 521.70,854.42 522.09,854.47 522.50,854.69">
        <request index="0"  response="10000000000" foes="10100110000" cont="1"/>
        <request index="1"  response="10000000000" foes="10100110000" cont="1"/>
        <request index="2"  response="01000000000" foes="01111110000" cont="0"/>
        <request index="3"  response="00100000000" foes="01110000000" cont="0"/>
        <request index="4"  response="00000000111" foes="11010000111" cont="0"/>
        <request index="5"  response="00000000111" foes="11010000111" cont="0"/>
        <request index="6"  response="00000000100" foes="11000000100" cont="0"/>
        <request index="7"  response="00100111100" foes="10100111100" cont="0"/>
        <request index="8"  response="00000000111" foes="00010001111" cont="0"/>
        <request index="9"  response="00001111000" foes="00001111100" cont="0"/>
        <request index="10" response="00011110000" foes="00011110011" cont="0"/>
    </junction>
    <junction id="81" type="traffic_light" x="456.69" y="957.11" incLanes="-110_0 -110_1 82_0 82_1 82_2 98_0 98_1 98_2 -102_0 -102_1 -102_2 :81_w1_0 :81_w2_0 :81_w3_0 :81_w0_0" intLanes=":81_13_0 :81_14_0 :81_15_0 :81_16_0 :81_4_0 :81_17_0 :81_18_0 :81_19_0 :81_20_0 :81_21_0 :81_10_0 :81_10_1 :81_22_0 :81_c0_0 :81_c1_0 :81_c2_0 :81_c3_0" shape="466.23,973.23 475.55,963.33 475.19,962.47 475.47,962.09 476.05,961.73 476.94,961.40 478.14,961.09 474.61,944.67 473.62,944.71 473.38,944.54 473.29,944.26 473.36,943.85 473.59,943.32 461.60,936.91 459.52,940.58 457.53,943.64 455.62,946.09 453.81,947.93 452.09,949.17 450.46,949.79 453.12,963.13 455.45,964.07 457.38,965.46 459.82,967.44 462.77,970.04">
        <request index="0"  response="10010000000010000" foes="10010000100010000" cont="1"/>
        <request index="1"  response="01011111000110000" foes="01011111100110000" cont="1"/>
        <request index="2"  response="00111110010110000" foes="00111110010110000" cont="1"/>
        <request index="3"  response="00110000000000000" foes="00110000000000000" cont="1"/>
        <request index="4"  response="10100000110000111" foes="10101000110000111" cont="0"/>
        <request index="5"  response="01100111110000110" foes="01100111110000110" cont="1"/>
        <request index="6"  response="01100110000000000" foes="01100110000000000" cont="1"/>
        <request index="7"  response="01011110000110000" foes="01011110000110100" cont="1"/>
        <request index="8"  response="11001110000110011" foes="11001110000110011" cont="1"/>
        <request index="9"  response="11000000000000010" foes="11000000000100010" cont="1"/>
        <request index="10" response="10100000111000010" foes="10100000111100110" cont="0"/>
        <request index="11" response="10100000110000110" foes="10100000111100110" cont="0"/>
        <request index="12" response="10010000110010110" foes="10010000110010110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000010001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000110001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000001111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111100010001" cont="0"/>
    </junction>
    <junction id="83" type="priority" x="923.26" y="653.81" incLanes="84_0 84_1 -116_0 -116_1 -116_2 :83_w1_0" intLanes=":83_0_0 :83_1_0 :83_3_0 :83_c0_0" shape="927.59,665.34 937.11,655.64 930.43,643.79 925.98,646.86 923.12,650.14 921.85,653.62 922.17,657.32 924.08,661.23">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="1"/>
        <request index="3" response="0001" foes="0111" cont="0"/>
    </junction>
    <junction id="85" type="traffic_light" x="1113.17" y="824.73" incLanes="-262_0 -262_1 -262_2 -425_0 -425_1 -425_2 378_0 378_1 378_2 86_0 86_1 :85_w1_0 :85_w2_0 :85_w3_0 :85_w0_0" intLanes=":85_0_0 :85_0_1 :85_14_0 :85_15_0 :85_16_0 :85_17_0 :85_17_1 :85_18_0 :85_19_0 :85_9_0 :85_20_0 :85_21_0 :85_22_0 :85_13_0 :85_c0_0 :85_c1_0 :85_c2_0 :85_c3_0" shape="1107.82,837.64 1120.99,834.24 1121.99,833.01 1123.48,832.45 1125.64,831.91 1128.46,831.40 1131.94,830.93 1129.93,814.25 1128.93,814.18 1128.67,813.98 1128.57,813.67 1128.64,813.25 1128.86,812.71 1116.79,806.45 1115.14,809.52 1113.69,811.95 1112.46,813.74 1111.43,814.91 1110.60,815.43 1109.99,815.32 1101.29,825.78 1103.47,827.71 1104.92,829.32 1105.88,830.87 1106.54,832.61 1107.11,834.79">
        <request index="0"  response="100100000000100000" foes="100100010001100000" cont="0"/>
        <request index="1"  response="100100000001100000" foes="100100010001100000" cont="0"/>
        <request index="2"  response="010101100011100000" foes="010111110011100000" cont="1"/>
        <request index="3"  response="001101001011100000" foes="001111001011100000" cont="1"/>
        <request index="4"  response="001110001000000000" foes="001110001000000000" cont="1"/>
        <request index="5"  response="101010011000001111" foes="101010011000001111" cont="1"/>
        <request index="6"  response="101010011000001111" foes="101010011000001111" cont="1"/>
        <request index="7"  response="011001111000001100" foes="011001111000001100" cont="1"/>
        <request index="8"  response="011000000000000000" foes="011000000000000000" cont="1"/>
        <request index="9"  response="010101000011110000" foes="010111000011111000" cont="0"/>
        <request index="10" response="110001000011000111" foes="110011000011100111" cont="1"/>
        <request index="11" response="110000000000000100" foes="110000000010000100" cont="1"/>
        <request index="12" response="101000011000001100" foes="101000011010001100" cont="1"/>
        <request index="13" response="100100011000001100" foes="100100011001111100" cont="0"/>
        <request index="14" response="000000000000000000" foes="000010001000011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000111111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111110000100" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110001100011" cont="0"/>
    </junction>
    <junction id="87" type="traffic_light" x="938.32" y="899.03" incLanes="88_0 88_1 96_0 96_1 96_2 -264_0 -264_1 -264_2 :87_w1_0 :87_w2_0 :87_w0_0" intLanes=":87_0_0 :87_6_0 :87_7_0 :87_8_0 :87_9_0 :87_5_0 :87_c0_0 :87_c1_0 :87_c2_0" shape="947.47,891.35 937.99,887.08 937.03,887.83 936.25,887.86 935.26,887.65 934.07,887.20 932.67,886.52 926.30,898.54 927.16,899.25 927.35,899.66 927.39,900.12 927.27,900.62 926.99,901.16 938.44,908.49 940.65,905.00 942.22,902.38 943.43,900.17 944.53,897.90 945.79,895.12">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="92" type="traffic_light" x="336.88" y="436.18" incLanes="93_0 93_1 93_2 -226_0 -226_1 -226_2 -232_0 -232_1 -230_0 -230_1 :92_w1_0 :92_w2_0 :92_w3_0 :92_w0_0" intLanes=":92_13_0 :92_1_0 :92_1_1 :92_14_0 :92_15_0 :92_5_0 :92_16_0 :92_17_0 :92_8_0 :92_18_0 :92_10_0 :92_19_0 :92_20_0 :92_c0_0 :92_c1_0 :92_c2_0 :92_c3_0" shape="336.65,451.89 348.25,444.79 347.89,443.80 347.96,443.43 348.20,443.13 348.61,442.91 349.18,442.77 347.10,429.33 344.31,429.54 343.33,429.42 342.64,429.14 342.22,428.70 342.08,428.11 328.48,428.11 328.54,431.39 328.59,433.92 328.43,436.01 327.88,437.96 326.73,440.07 324.80,442.62 332.82,449.25 333.81,448.86 334.41,449.14 335.09,449.74 335.83,450.66">
        <request index="0"  response="10010000000000000" foes="10010001000100000" cont="1"/>
        <request index="1"  response="01011100000000000" foes="01011111001100000" cont="0"/>
        <request index="2"  response="01011100001000000" foes="01011111001100000" cont="0"/>
        <request index="3"  response="00111100111000000" foes="00111100111100000" cont="1"/>
        <request index="4"  response="00110000100000000" foes="00111000100000000" cont="1"/>
        <request index="5"  response="10100001100001111" foes="10101001100001111" cont="0"/>
        <request index="6"  response="01100101100001110" foes="01100101100001110" cont="1"/>
        <request index="7"  response="01100100000000000" foes="01100100000001000" cont="1"/>
        <request index="8"  response="01011100001010000" foes="01011100001111000" cont="0"/>
        <request index="9"  response="11001100001000111" foes="11001100001100111" cont="1"/>
        <request index="10" response="11000000000000110" foes="11000000000000110" cont="0"/>
        <request index="11" response="10100001110001110" foes="10100001111001110" cont="1"/>
        <request index="12" response="10010001100111110" foes="10010001100111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100011111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111000" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000110" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000100001" cont="0"/>
    </junction>

    <junction id=":1_15_0" type="internal" x="736.24" y="679.81" incLanes=":1_0_0" intLanes=":1_5_0 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1_16_0" type="internal" x="740.69" y="675.54" incLanes=":1_3_0 -3_1" intLanes=":1_5_0 :1_6_0 :1_7_0 :1_8_0 :1_8_1 :1_12_0 :1_12_1 :1_14_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_17_0" type="internal" x="744.62" y="669.74" incLanes=":1_4_0" intLanes=":1_8_0 :1_8_1 :1_14_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_18_0" type="internal" x="739.38" y="666.97" incLanes=":1_6_0 -11_1 -11_2" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_8_0 :1_8_1 :1_10_0 :1_11_0 :1_12_0 :1_12_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_19_0" type="internal" x="735.23" y="662.38" incLanes=":1_7_0" intLanes=":1_3_0 :1_12_0 :1_12_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_20_0" type="internal" x="730.78" y="667.99" incLanes=":1_10_0 -21_1 -21_2" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_5_0 :1_6_0 :1_12_0 :1_12_1 :1_14_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_21_0" type="internal" x="726.46" y="673.17" incLanes=":1_11_0" intLanes=":1_1_0 :1_1_1 :1_6_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_22_0" type="internal" x="732.92" y="676.63" incLanes=":1_14_0 -7_1" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_4_0 :1_5_0 :1_8_0 :1_8_1 :1_10_0 :1_c0_0 :1_c3_0"/>
    <junction id=":10_21_0" type="internal" x="685.20" y="823.54" incLanes=":10_0_0" intLanes=":10_6_0 :10_11_0 :10_16_0 :10_c0_0 :10_c4_0"/>
    <junction id=":10_22_0" type="internal" x="682.02" y="806.15" incLanes=":10_1_0" intLanes=":10_6_0 :10_7_0 :10_11_0 :10_12_0 :10_16_0 :10_17_0 :10_18_0 :10_19_0 :10_20_0 :10_c0_0 :10_c3_0"/>
    <junction id=":10_23_0" type="internal" x="696.96" y="812.08" incLanes=":10_4_0" intLanes=":10_6_0 :10_7_0 :10_8_0 :10_9_0 :10_10_0 :10_14_0 :10_15_0 :10_19_0 :10_20_0 :10_c0_0 :10_c1_0"/>
    <junction id=":10_24_0" type="internal" x="695.87" y="822.86" incLanes=":10_5_0" intLanes=":10_10_0 :10_15_0 :10_20_0 :10_c0_0 :10_c1_0"/>
    <junction id=":10_25_0" type="internal" x="684.89" y="823.29" incLanes=":10_6_0" intLanes=":10_0_0 :10_1_0 :10_2_0 :10_2_1 :10_4_0 :10_10_0 :10_11_0 :10_15_0 :10_16_0 :10_20_0 :10_c1_0 :10_c4_0"/>
    <junction id=":10_26_0" type="internal" x="693.77" y="801.12" incLanes=":10_8_0" intLanes=":10_2_0 :10_2_1 :10_4_0 :10_10_0 :10_11_0 :10_12_0 :10_13_0 :10_14_0 :10_18_0 :10_19_0 :10_c1_0 :10_c2_0"/>
    <junction id=":10_27_0" type="internal" x="697.31" y="809.16" incLanes=":10_9_0" intLanes=":10_4_0 :10_14_0 :10_19_0 :10_c1_0 :10_c2_0"/>
    <junction id=":10_28_0" type="internal" x="695.81" y="822.87" incLanes=":10_10_0" intLanes=":10_4_0 :10_5_0 :10_6_0 :10_7_0 :10_8_0 :10_14_0 :10_15_0 :10_19_0 :10_20_0 :10_c0_0 :10_c2_0"/>
    <junction id=":10_29_0" type="internal" x="690.91" y="807.51" incLanes=":10_12_0 -56_1" intLanes=":10_1_0 :10_2_0 :10_2_1 :10_7_0 :10_8_0 :10_14_0 :10_15_0 :10_16_0 :10_17_0 :10_18_0 :10_c2_0 :10_c3_0"/>
    <junction id=":10_30_0" type="internal" x="689.34" y="799.76" incLanes=":10_13_0" intLanes=":10_2_0 :10_2_1 :10_8_0 :10_18_0 :10_c2_0 :10_c3_0"/>
    <junction id=":10_31_0" type="internal" x="697.13" y="810.63" incLanes=":10_14_0" intLanes=":10_2_0 :10_2_1 :10_4_0 :10_8_0 :10_9_0 :10_10_0 :10_11_0 :10_12_0 :10_18_0 :10_19_0 :10_c1_0 :10_c3_0"/>
    <junction id=":10_32_0" type="internal" x="684.31" y="822.81" incLanes=":10_16_0" intLanes=":10_0_0 :10_1_0 :10_6_0 :10_7_0 :10_11_0 :10_12_0 :10_18_0 :10_19_0 :10_20_0 :10_c3_0 :10_c4_0"/>
    <junction id=":10_33_0" type="internal" x="681.85" y="806.33" incLanes=":10_17_0" intLanes=":10_1_0 :10_7_0 :10_12_0 :10_c3_0 :10_c4_0"/>
    <junction id=":10_34_0" type="internal" x="683.89" y="819.72" incLanes=":10_19_0 11_1" intLanes=":10_1_0 :10_2_0 :10_2_1 :10_4_0 :10_7_0 :10_8_0 :10_9_0 :10_10_0 :10_11_0 :10_14_0 :10_15_0 :10_16_0 :10_c1_0 :10_c4_0"/>
    <junction id=":10_35_0" type="internal" x="681.97" y="822.34" incLanes=":10_20_0 11_1" intLanes=":10_1_0 :10_2_0 :10_2_1 :10_4_0 :10_5_0 :10_6_0 :10_10_0 :10_11_0 :10_15_0 :10_16_0 :10_c0_0 :10_c4_0"/>
    <junction id=":101_13_0" type="internal" x="256.68" y="1000.04" incLanes=":101_2_0 -246_1 -246_2" intLanes=":101_5_0 :101_6_0 :101_9_0 :101_10_0 :101_11_0 :101_12_0 :101_c0_0 :101_c2_0"/>
    <junction id=":101_14_0" type="internal" x="257.92" y="1002.36" incLanes=":101_3_0 -246_1 -246_2" intLanes=":101_5_0 :101_6_0 :101_7_0 :101_8_0 :101_11_0 :101_12_0 :101_c0_0 :101_c1_0"/>
    <junction id=":101_15_0" type="internal" x="261.77" y="999.71" incLanes=":101_4_0" intLanes=":101_8_0 :101_12_0 :101_c0_0 :101_c1_0"/>
    <junction id=":101_16_0" type="internal" x="250.55" y="994.37" incLanes=":101_5_0" intLanes=":101_0_0 :101_0_1 :101_2_0 :101_3_0 :101_8_0 :101_9_0 :101_12_0 :101_c1_0 :101_c3_0"/>
    <junction id=":101_17_0" type="internal" x="258.13" y="987.05" incLanes=":101_6_0" intLanes=":101_2_0 :101_3_0 :101_8_0 :101_9_0 :101_10_0 :101_11_0 :101_c1_0 :101_c2_0"/>
    <junction id=":101_18_0" type="internal" x="263.31" y="989.77" incLanes=":101_7_0" intLanes=":101_3_0 :101_11_0 :101_c1_0 :101_c2_0"/>
    <junction id=":101_19_0" type="internal" x="250.73" y="994.11" incLanes=":101_9_0" intLanes=":101_0_0 :101_0_1 :101_2_0 :101_5_0 :101_6_0 :101_11_0 :101_12_0 :101_c2_0 :101_c3_0"/>
    <junction id=":101_20_0" type="internal" x="257.03" y="986.74" incLanes=":101_10_0" intLanes=":101_2_0 :101_6_0 :101_c2_0 :101_c3_0"/>
    <junction id=":101_21_0" type="internal" x="263.98" y="993.17" incLanes=":101_11_0" intLanes=":101_2_0 :101_3_0 :101_6_0 :101_7_0 :101_8_0 :101_9_0 :101_c1_0 :101_c3_0"/>
    <junction id=":109_6_0" type="internal" x="615.46" y="1108.88" incLanes=":109_1_0 110_1 110_2" intLanes=":109_3_0 :109_4_0 :109_5_0 :109_c0_0 :109_c1_0"/>
    <junction id=":109_7_0" type="internal" x="618.85" y="1105.43" incLanes=":109_2_0" intLanes=":109_5_0 :109_c0_0 :109_c1_0"/>
    <junction id=":109_8_0" type="internal" x="606.65" y="1099.84" incLanes=":109_3_0" intLanes=":109_0_0 :109_1_0 :109_5_0 :109_c1_0 :109_c2_0"/>
    <junction id=":109_9_0" type="internal" x="615.63" y="1097.77" incLanes=":109_4_0" intLanes=":109_1_0 :109_c1_0 :109_c2_0"/>
    <junction id=":115_6_0" type="internal" x="1047.30" y="589.47" incLanes=":115_0_0" intLanes=":115_c0_0 :115_c2_0"/>
    <junction id=":115_7_0" type="internal" x="1052.32" y="585.68" incLanes=":115_1_0 116_1" intLanes=":115_3_0 :115_5_0 :115_c0_0 :115_c1_0"/>
    <junction id=":115_8_0" type="internal" x="1043.25" y="581.80" incLanes=":115_4_0" intLanes=":115_c1_0 :115_c2_0"/>
    <junction id=":2_15_0" type="internal" x="596.83" y="590.90" incLanes=":2_0_0" intLanes=":2_5_0 :2_5_1 :2_10_0 :2_c0_0 :2_c3_0"/>
    <junction id=":2_16_0" type="internal" x="602.70" y="585.25" incLanes=":2_3_0 -23_1" intLanes=":2_5_0 :2_5_1 :2_7_0 :2_8_0 :2_9_0 :2_12_0 :2_12_1 :2_14_0 :2_c0_0 :2_c1_0"/>
    <junction id=":2_17_0" type="internal" x="605.27" y="581.17" incLanes=":2_4_0" intLanes=":2_9_0 :2_14_0 :2_c0_0 :2_c1_0"/>
    <junction id=":2_18_0" type="internal" x="605.42" y="575.42" incLanes=":2_7_0 -41_1" intLanes=":2_1_0 :2_1_1 :2_3_0 :2_9_0 :2_10_0 :2_11_0 :2_12_0 :2_12_1 :2_c1_0 :2_c2_0"/>
    <junction id=":2_19_0" type="internal" x="600.48" y="570.58" incLanes=":2_8_0" intLanes=":2_3_0 :2_12_0 :2_12_1 :2_c1_0 :2_c2_0"/>
    <junction id=":2_20_0" type="internal" x="596.29" y="576.29" incLanes=":2_10_0 3_1 3_2" intLanes=":2_0_0 :2_1_0 :2_1_1 :2_5_0 :2_5_1 :2_7_0 :2_12_0 :2_12_1 :2_14_0 :2_c2_0 :2_c3_0"/>
    <junction id=":2_21_0" type="internal" x="589.67" y="577.25" incLanes=":2_11_0" intLanes=":2_1_0 :2_1_1 :2_7_0 :2_c2_0 :2_c3_0"/>
    <junction id=":2_22_0" type="internal" x="594.35" y="585.01" incLanes=":2_14_0 -25_1" intLanes=":2_1_0 :2_1_1 :2_3_0 :2_4_0 :2_5_0 :2_5_1 :2_9_0 :2_10_0 :2_c0_0 :2_c3_0"/>
    <junction id=":20_8_0" type="internal" x="907.87" y="753.88" incLanes=":20_5_0 -61_1" intLanes=":20_0_0 :20_0_1 :20_2_0 :20_7_0 :20_c1_0 :20_c2_0"/>
    <junction id=":22_6_0" type="internal" x="544.84" y="516.78" incLanes=":22_0_0" intLanes=":22_3_0 :22_c0_0 :22_c2_0"/>
    <junction id=":22_7_0" type="internal" x="529.74" y="507.93" incLanes=":22_1_0" intLanes=":22_3_0 :22_4_0 :22_5_0 :22_c0_0 :22_c1_0"/>
    <junction id=":22_8_0" type="internal" x="550.39" y="509.00" incLanes=":22_2_0" intLanes=":22_c0_0 :22_c1_0"/>
    <junction id=":22_9_0" type="internal" x="530.86" y="505.00" incLanes=":22_3_0 23_1 23_2" intLanes=":22_0_0 :22_1_0 :22_5_0 :22_c1_0 :22_c2_0"/>
    <junction id=":22_10_0" type="internal" x="531.89" y="513.31" incLanes=":22_4_0" intLanes=":22_1_0 :22_c1_0 :22_c2_0"/>
    <junction id=":22_11_0" type="internal" x="547.50" y="511.16" incLanes=":22_5_0" intLanes=":22_1_0 :22_3_0 :22_c0_0 :22_c2_0"/>
    <junction id=":222_7_0" type="internal" x="640.07" y="325.79" incLanes=":222_0_0" intLanes=":222_4_0 :222_c0_0 :222_c2_0"/>
    <junction id=":222_8_0" type="internal" x="644.22" y="318.49" incLanes=":222_4_0 223_1" intLanes=":222_0_0 :222_1_0 :222_6_0 :222_c1_0 :222_c2_0"/>
    <junction id=":225_7_0" type="internal" x="477.86" y="409.04" incLanes=":225_3_0" intLanes=":225_6_0 :225_c0_0 :225_c1_0"/>
    <junction id=":229_21_0" type="internal" x="223.43" y="592.69" incLanes=":229_0_0" intLanes=":229_6_0 :229_11_0 :229_16_0 :229_c0_0 :229_c4_0"/>
    <junction id=":229_22_0" type="internal" x="206.28" y="587.26" incLanes=":229_1_0" intLanes=":229_6_0 :229_7_0 :229_11_0 :229_12_0 :229_16_0 :229_17_0 :229_18_0 :229_19_0 :229_20_0 :229_c0_0 :229_c3_0"/>
    <junction id=":229_23_0" type="internal" x="220.09" y="587.92" incLanes=":229_4_0 -278_1" intLanes=":229_6_0 :229_7_0 :229_8_0 :229_9_0 :229_10_0 :229_14_0 :229_15_0 :229_19_0 :229_20_0 :229_c0_0 :229_c1_0"/>
    <junction id=":229_24_0" type="internal" x="224.21" y="588.19" incLanes=":229_5_0" intLanes=":229_10_0 :229_15_0 :229_20_0 :229_c0_0 :229_c1_0"/>
    <junction id=":229_25_0" type="internal" x="216.81" y="592.14" incLanes=":229_6_0" intLanes=":229_0_0 :229_1_0 :229_2_0 :229_2_1 :229_4_0 :229_10_0 :229_11_0 :229_15_0 :229_16_0 :229_20_0 :229_c1_0 :229_c4_0"/>
    <junction id=":229_26_0" type="internal" x="218.91" y="579.89" incLanes=":229_8_0 -284_1" intLanes=":229_2_0 :229_2_1 :229_4_0 :229_10_0 :229_11_0 :229_12_0 :229_13_0 :229_14_0 :229_18_0 :229_19_0 :229_c1_0 :229_c2_0"/>
    <junction id=":229_27_0" type="internal" x="215.11" y="576.81" incLanes=":229_9_0" intLanes=":229_4_0 :229_14_0 :229_19_0 :229_c1_0 :229_c2_0"/>
    <junction id=":229_28_0" type="internal" x="211.96" y="577.16" incLanes=":229_11_0 -332_1" intLanes=":229_0_0 :229_1_0 :229_2_0 :229_2_1 :229_6_0 :229_7_0 :229_8_0 :229_14_0 :229_15_0 :229_16_0 :229_19_0 :229_20_0 :229_c2_0 :229_c4_0"/>
    <junction id=":229_29_0" type="internal" x="210.76" y="576.10" incLanes=":229_12_0 -332_1" intLanes=":229_1_0 :229_2_0 :229_2_1 :229_7_0 :229_8_0 :229_14_0 :229_15_0 :229_16_0 :229_17_0 :229_18_0 :229_c2_0 :229_c3_0"/>
    <junction id=":229_30_0" type="internal" x="205.58" y="580.24" incLanes=":229_13_0" intLanes=":229_2_0 :229_2_1 :229_8_0 :229_18_0 :229_c2_0 :229_c3_0"/>
    <junction id=":229_31_0" type="internal" x="208.23" y="583.68" incLanes=":229_15_0 230_1" intLanes=":229_2_0 :229_2_1 :229_4_0 :229_5_0 :229_6_0 :229_7_0 :229_10_0 :229_11_0 :229_12_0 :229_18_0 :229_19_0 :229_20_0 :229_c0_0 :229_c3_0"/>
    <junction id=":229_32_0" type="internal" x="207.39" y="583.94" incLanes=":229_16_0 230_1" intLanes=":229_0_0 :229_1_0 :229_6_0 :229_7_0 :229_11_0 :229_12_0 :229_18_0 :229_19_0 :229_20_0 :229_c3_0 :229_c4_0"/>
    <junction id=":229_33_0" type="internal" x="206.30" y="587.32" incLanes=":229_17_0" intLanes=":229_1_0 :229_7_0 :229_12_0 :229_c3_0 :229_c4_0"/>
    <junction id=":229_34_0" type="internal" x="206.01" y="579.77" incLanes=":229_18_0" intLanes=":229_1_0 :229_2_0 :229_2_1 :229_7_0 :229_8_0 :229_12_0 :229_13_0 :229_14_0 :229_15_0 :229_16_0 :229_c2_0 :229_c4_0"/>
    <junction id=":229_35_0" type="internal" x="223.66" y="588.69" incLanes=":229_20_0" intLanes=":229_1_0 :229_2_0 :229_2_1 :229_4_0 :229_5_0 :229_6_0 :229_10_0 :229_11_0 :229_15_0 :229_16_0 :229_c0_0 :229_c4_0"/>
    <junction id=":231_6_0" type="internal" x="324.06" y="251.12" incLanes=":231_0_0" intLanes=":231_c0_0 :231_c2_0"/>
    <junction id=":231_7_0" type="internal" x="333.78" y="237.36" incLanes=":231_3_0 232_2" intLanes=":231_1_0 :231_5_0 :231_c1_0 :231_c2_0"/>
    <junction id=":231_8_0" type="internal" x="331.04" y="239.12" incLanes=":231_4_0" intLanes=":231_1_0 :231_c1_0 :231_c2_0"/>
    <junction id=":231_9_0" type="internal" x="337.55" y="254.78" incLanes=":231_5_0" intLanes=":231_1_0 :231_2_0 :231_3_0 :231_c0_0 :231_c2_0"/>
    <junction id=":235_7_0" type="internal" x="867.17" y="1011.08" incLanes=":235_1_0 236_1 236_2" intLanes=":235_3_0 :235_5_0 :235_5_1 :235_c0_0 :235_c1_0"/>
    <junction id=":235_8_0" type="internal" x="872.53" y="1005.63" incLanes=":235_2_0" intLanes=":235_5_0 :235_5_1 :235_c0_0 :235_c1_0"/>
    <junction id=":235_9_0" type="internal" x="863.09" y="1009.17" incLanes=":235_3_0" intLanes=":235_0_0 :235_1_0 :235_5_0 :235_5_1 :235_c1_0 :235_c2_0"/>
    <junction id=":235_10_0" type="internal" x="864.51" y="1002.58" incLanes=":235_4_0" intLanes=":235_c1_0 :235_c2_0"/>
    <junction id=":237_7_0" type="internal" x="299.43" y="1100.53" incLanes=":237_4_0" intLanes=":237_c1_0 :237_c2_0"/>
    <junction id=":24_6_0" type="internal" x="670.29" y="467.16" incLanes=":24_0_0" intLanes=":24_3_0 :24_c0_0 :24_c2_0"/>
    <junction id=":24_7_0" type="internal" x="666.64" y="458.87" incLanes=":24_1_0" intLanes=":24_3_0 :24_4_0 :24_5_0 :24_c0_0 :24_c1_0"/>
    <junction id=":24_8_0" type="internal" x="674.06" y="461.92" incLanes=":24_2_0" intLanes=":24_5_0 :24_c0_0 :24_c1_0"/>
    <junction id=":24_9_0" type="internal" x="666.05" y="465.59" incLanes=":24_5_0 -223_1 -223_2" intLanes=":24_1_0 :24_2_0 :24_3_0 :24_c0_0 :24_c2_0"/>
    <junction id=":245_3_0" type="internal" x="116.92" y="892.69" incLanes=":245_1_0" intLanes=":245_c0_0"/>
    <junction id=":245_3_1" type="internal" x="114.69" y="895.89" incLanes=":245_1_1" intLanes=":245_c0_0"/>
    <junction id=":247_15_0" type="internal" x="701.24" y="1276.71" incLanes=":247_0_0" intLanes=":247_5_0 :247_5_1 :247_11_0 :247_c0_0 :247_c3_0"/>
    <junction id=":247_16_0" type="internal" x="713.70" y="1279.79" incLanes=":247_3_0 248_1" intLanes=":247_5_0 :247_5_1 :247_7_0 :247_8_0 :247_9_0 :247_9_1 :247_13_0 :247_14_0 :247_c0_0 :247_c1_0"/>
    <junction id=":247_17_0" type="internal" x="720.30" y="1278.09" incLanes=":247_4_0" intLanes=":247_9_0 :247_9_1 :247_14_0 :247_c0_0 :247_c1_0"/>
    <junction id=":247_18_0" type="internal" x="716.64" y="1272.57" incLanes=":247_7_0 -377_1" intLanes=":247_1_0 :247_1_1 :247_3_0 :247_9_0 :247_9_1 :247_11_0 :247_12_0 :247_13_0 :247_c1_0 :247_c2_0"/>
    <junction id=":247_19_0" type="internal" x="723.39" y="1272.06" incLanes=":247_8_0" intLanes=":247_3_0 :247_13_0 :247_c1_0 :247_c2_0"/>
    <junction id=":247_20_0" type="internal" x="708.54" y="1262.11" incLanes=":247_11_0 -349_1" intLanes=":247_0_0 :247_1_0 :247_1_1 :247_5_0 :247_5_1 :247_7_0 :247_13_0 :247_14_0 :247_c2_0 :247_c3_0"/>
    <junction id=":247_21_0" type="internal" x="701.86" y="1263.72" incLanes=":247_12_0" intLanes=":247_1_0 :247_1_1 :247_7_0 :247_c2_0 :247_c3_0"/>
    <junction id=":247_22_0" type="internal" x="704.67" y="1270.70" incLanes=":247_14_0 -353_1" intLanes=":247_1_0 :247_1_1 :247_3_0 :247_4_0 :247_5_0 :247_5_1 :247_9_0 :247_9_1 :247_11_0 :247_c0_0 :247_c3_0"/>
    <junction id=":249_13_0" type="internal" x="1220.77" y="641.19" incLanes=":249_3_0" intLanes=":249_7_0 :249_7_1 :249_12_0 :249_c0_0 :249_c1_0"/>
    <junction id=":249_14_0" type="internal" x="1214.85" y="633.71" incLanes=":249_5_0 -378_1" intLanes=":249_1_0 :249_2_0 :249_7_0 :249_7_1 :249_9_0 :249_10_0 :249_11_0 :249_c1_0 :249_c2_0"/>
    <junction id=":249_15_0" type="internal" x="1205.77" y="638.56" incLanes=":249_10_0" intLanes=":249_1_0 :249_5_0 :249_c2_0 :249_c3_0"/>
    <junction id=":249_16_0" type="internal" x="1206.74" y="642.31" incLanes=":249_12_0 -382_1" intLanes=":249_1_0 :249_2_0 :249_3_0 :249_4_0 :249_7_0 :249_7_1 :249_9_0 :249_c0_0 :249_c3_0"/>
    <junction id=":257_14_0" type="internal" x="1052.81" y="423.35" incLanes=":257_0_0" intLanes=":257_5_0 :257_9_0 :257_c0_0 :257_c3_0"/>
    <junction id=":257_15_0" type="internal" x="1055.41" y="416.71" incLanes=":257_3_0 337_1" intLanes=":257_5_0 :257_6_0 :257_7_0 :257_8_0 :257_11_0 :257_11_1 :257_13_0 :257_c0_0 :257_c1_0"/>
    <junction id=":257_16_0" type="internal" x="1057.15" y="412.87" incLanes=":257_4_0" intLanes=":257_8_0 :257_13_0 :257_c0_0 :257_c1_0"/>
    <junction id=":257_17_0" type="internal" x="1051.14" y="411.58" incLanes=":257_6_0 258_1 258_2" intLanes=":257_1_0 :257_1_1 :257_3_0 :257_8_0 :257_9_0 :257_10_0 :257_11_0 :257_11_1 :257_c1_0 :257_c2_0"/>
    <junction id=":257_18_0" type="internal" x="1045.18" y="410.13" incLanes=":257_7_0" intLanes=":257_3_0 :257_11_0 :257_11_1 :257_c1_0 :257_c2_0"/>
    <junction id=":257_19_0" type="internal" x="1042.78" y="415.79" incLanes=":257_9_0 -392_1 -392_2" intLanes=":257_0_0 :257_1_0 :257_1_1 :257_5_0 :257_6_0 :257_11_0 :257_11_1 :257_13_0 :257_c2_0 :257_c3_0"/>
    <junction id=":257_20_0" type="internal" x="1042.86" y="422.86" incLanes=":257_10_0" intLanes=":257_1_0 :257_1_1 :257_6_0 :257_c2_0 :257_c3_0"/>
    <junction id=":257_21_0" type="internal" x="1048.94" y="421.36" incLanes=":257_13_0 -416_1" intLanes=":257_1_0 :257_1_1 :257_3_0 :257_4_0 :257_5_0 :257_8_0 :257_9_0 :257_c0_0 :257_c3_0"/>
    <junction id=":261_9_0" type="internal" x="1141.50" y="949.18" incLanes=":261_0_0" intLanes=":261_5_0 :261_c0_0 :261_c2_0"/>
    <junction id=":261_10_0" type="internal" x="1142.71" y="934.95" incLanes=":261_5_0 -418_1 -418_2" intLanes=":261_0_0 :261_1_0 :261_1_1 :261_8_0 :261_c1_0 :261_c2_0"/>
    <junction id=":261_11_0" type="internal" x="1148.89" y="944.15" incLanes=":261_8_0" intLanes=":261_1_0 :261_1_1 :261_3_0 :261_3_1 :261_5_0 :261_c0_0 :261_c2_0"/>
    <junction id=":266_16_0" type="internal" x="628.90" y="165.32" incLanes=":266_0_0" intLanes=":266_5_0 :266_5_1 :266_11_0 :266_c0_0 :266_c3_0"/>
    <junction id=":266_17_0" type="internal" x="631.71" y="162.21" incLanes=":266_3_0 -429_1" intLanes=":266_5_0 :266_5_1 :266_7_0 :266_8_0 :266_9_0 :266_9_1 :266_13_0 :266_13_1 :266_15_0 :266_c0_0 :266_c1_0"/>
    <junction id=":266_18_0" type="internal" x="638.03" y="165.73" incLanes=":266_4_0" intLanes=":266_9_0 :266_9_1 :266_15_0 :266_c0_0 :266_c1_0"/>
    <junction id=":266_19_0" type="internal" x="637.27" y="152.26" incLanes=":266_7_0 -431_1" intLanes=":266_1_0 :266_1_1 :266_3_0 :266_9_0 :266_9_1 :266_11_0 :266_12_0 :266_13_0 :266_13_1 :266_c1_0 :266_c2_0"/>
    <junction id=":266_20_0" type="internal" x="632.51" y="147.49" incLanes=":266_8_0" intLanes=":266_3_0 :266_13_0 :266_13_1 :266_c1_0 :266_c2_0"/>
    <junction id=":266_21_0" type="internal" x="630.03" y="150.72" incLanes=":266_11_0 267_1" intLanes=":266_0_0 :266_1_0 :266_1_1 :266_5_0 :266_5_1 :266_7_0 :266_13_0 :266_13_1 :266_15_0 :266_c2_0 :266_c3_0"/>
    <junction id=":266_22_0" type="internal" x="623.54" y="150.97" incLanes=":266_12_0" intLanes=":266_1_0 :266_1_1 :266_7_0 :266_c2_0 :266_c3_0"/>
    <junction id=":266_23_0" type="internal" x="625.88" y="159.12" incLanes=":266_15_0 -447_1 -447_2" intLanes=":266_1_0 :266_1_1 :266_3_0 :266_4_0 :266_5_0 :266_5_1 :266_9_0 :266_9_1 :266_11_0 :266_c0_0 :266_c3_0"/>
    <junction id=":277_8_0" type="internal" x="112.99" y="498.48" incLanes=":277_0_0" intLanes=":277_4_0 :277_c0_0 :277_c2_0"/>
    <junction id=":277_9_0" type="internal" x="105.89" y="487.20" incLanes=":277_4_0 278_1 278_2" intLanes=":277_0_0 :277_1_0 :277_1_1 :277_7_0 :277_c1_0 :277_c2_0"/>
    <junction id=":277_10_0" type="internal" x="104.24" y="494.15" incLanes=":277_5_0" intLanes=":277_1_0 :277_1_1 :277_c1_0 :277_c2_0"/>
    <junction id=":277_10_1" type="internal" x="104.48" y="490.15" incLanes=":277_5_1" intLanes=":277_1_0 :277_1_1 :277_c1_0 :277_c2_0"/>
    <junction id=":277_11_0" type="internal" x="119.65" y="492.88" incLanes=":277_7_0" intLanes=":277_1_0 :277_1_1 :277_3_0 :277_4_0 :277_c0_0 :277_c2_0"/>
    <junction id=":283_3_0" type="internal" x="77.10" y="621.29" incLanes=":283_2_0" intLanes=":283_c0_0"/>
    <junction id=":389_3_0" type="internal" x="1323.15" y="791.34" incLanes=":389_2_0" intLanes=":389_c0_0"/>
    <junction id=":40_13_0" type="internal" x="512.22" y="624.29" incLanes=":40_1_0" intLanes=":40_4_0 :40_5_0 :40_8_0 :40_9_0 :40_10_0 :40_11_0 :40_11_1 :40_c0_0 :40_c2_0"/>
    <junction id=":40_14_0" type="internal" x="518.96" y="629.95" incLanes=":40_2_0" intLanes=":40_4_0 :40_5_0 :40_6_0 :40_7_0 :40_10_0 :40_11_0 :40_11_1 :40_c0_0 :40_c1_0"/>
    <junction id=":40_15_0" type="internal" x="521.50" y="637.74" incLanes=":40_3_0" intLanes=":40_7_0 :40_11_0 :40_11_1 :40_c0_0 :40_c1_0"/>
    <junction id=":40_16_0" type="internal" x="501.15" y="629.60" incLanes=":40_4_0" intLanes=":40_0_0 :40_1_0 :40_2_0 :40_7_0 :40_8_0 :40_11_0 :40_11_1 :40_c1_0 :40_c3_0"/>
    <junction id=":40_17_0" type="internal" x="512.28" y="624.30" incLanes=":40_5_0" intLanes=":40_1_0 :40_2_0 :40_7_0 :40_8_0 :40_9_0 :40_10_0 :40_c1_0 :40_c2_0"/>
    <junction id=":40_18_0" type="internal" x="515.48" y="624.09" incLanes=":40_6_0" intLanes=":40_2_0 :40_10_0 :40_c1_0 :40_c2_0"/>
    <junction id=":40_19_0" type="internal" x="518.47" y="640.64" incLanes=":40_7_0" intLanes=":40_2_0 :40_3_0 :40_4_0 :40_5_0 :40_10_0 :40_11_0 :40_11_1 :40_c0_0 :40_c2_0"/>
    <junction id=":40_20_0" type="internal" x="501.27" y="629.45" incLanes=":40_8_0" intLanes=":40_0_0 :40_1_0 :40_4_0 :40_5_0 :40_10_0 :40_11_0 :40_11_1 :40_c2_0 :40_c3_0"/>
    <junction id=":40_21_0" type="internal" x="507.75" y="623.33" incLanes=":40_9_0" intLanes=":40_1_0 :40_5_0 :40_c2_0 :40_c3_0"/>
    <junction id=":40_22_0" type="internal" x="518.27" y="628.78" incLanes=":40_10_0" intLanes=":40_1_0 :40_2_0 :40_5_0 :40_6_0 :40_7_0 :40_8_0 :40_c1_0 :40_c3_0"/>
    <junction id=":45_13_0" type="internal" x="720.99" y="963.95" incLanes=":45_0_0" intLanes=":45_4_0 :45_9_0 :45_c0_0 :45_c3_0"/>
    <junction id=":45_14_0" type="internal" x="725.42" y="960.09" incLanes=":45_2_0 74_1 74_2" intLanes=":45_4_0 :45_5_0 :45_6_0 :45_7_0 :45_7_1 :45_11_0 :45_12_0 :45_c0_0 :45_c1_0"/>
    <junction id=":45_15_0" type="internal" x="726.48" y="953.45" incLanes=":45_3_0" intLanes=":45_7_0 :45_7_1 :45_12_0 :45_c0_0 :45_c1_0"/>
    <junction id=":45_16_0" type="internal" x="720.26" y="963.42" incLanes=":45_4_0" intLanes=":45_0_0 :45_1_0 :45_2_0 :45_7_0 :45_7_1 :45_9_0 :45_12_0 :45_c1_0 :45_c3_0"/>
    <junction id=":45_17_0" type="internal" x="721.63" y="950.31" incLanes=":45_5_0 -234_1" intLanes=":45_1_0 :45_2_0 :45_7_0 :45_7_1 :45_9_0 :45_10_0 :45_11_0 :45_c1_0 :45_c2_0"/>
    <junction id=":45_18_0" type="internal" x="714.71" y="948.20" incLanes=":45_6_0" intLanes=":45_2_0 :45_11_0 :45_c1_0 :45_c2_0"/>
    <junction id=":45_19_0" type="internal" x="714.80" y="955.21" incLanes=":45_9_0 -236_1" intLanes=":45_0_0 :45_1_0 :45_4_0 :45_5_0 :45_11_0 :45_12_0 :45_c2_0 :45_c3_0"/>
    <junction id=":45_20_0" type="internal" x="711.22" y="957.27" incLanes=":45_10_0" intLanes=":45_1_0 :45_5_0 :45_c2_0 :45_c3_0"/>
    <junction id=":45_21_0" type="internal" x="718.60" y="947.37" incLanes=":45_11_0" intLanes=":45_1_0 :45_2_0 :45_5_0 :45_6_0 :45_7_0 :45_7_1 :45_9_0 :45_c1_0 :45_c3_0"/>
    <junction id=":45_22_0" type="internal" x="717.78" y="962.81" incLanes=":45_12_0 46_1" intLanes=":45_1_0 :45_2_0 :45_3_0 :45_4_0 :45_7_0 :45_7_1 :45_9_0 :45_c0_0 :45_c3_0"/>
    <junction id=":47_7_0" type="internal" x="812.72" y="825.97" incLanes=":47_2_0" intLanes=":47_6_0 :47_c0_0 :47_c1_0"/>
    <junction id=":47_7_1" type="internal" x="811.06" y="829.11" incLanes=":47_2_1" intLanes=":47_6_0 :47_c0_0 :47_c1_0"/>
    <junction id=":47_8_0" type="internal" x="809.18" y="817.16" incLanes=":47_5_0" intLanes=":47_1_0 :47_c1_0 :47_c2_0"/>
    <junction id=":51_7_0" type="internal" x="601.61" y="738.33" incLanes=":51_0_0" intLanes=":51_4_0 :51_c0_0 :51_c2_0"/>
    <junction id=":51_8_0" type="internal" x="601.99" y="729.53" incLanes=":51_4_0 52_1" intLanes=":51_0_0 :51_1_0 :51_6_0 :51_c1_0 :51_c2_0"/>
    <junction id=":55_13_0" type="internal" x="588.10" y="918.60" incLanes=":55_1_0" intLanes=":55_4_0 :55_5_0 :55_8_0 :55_9_0 :55_10_0 :55_11_0 :55_11_1 :55_c0_0 :55_c2_0"/>
    <junction id=":55_14_0" type="internal" x="602.69" y="918.62" incLanes=":55_2_0" intLanes=":55_4_0 :55_5_0 :55_6_0 :55_7_0 :55_10_0 :55_11_0 :55_11_1 :55_c0_0 :55_c1_0"/>
    <junction id=":55_15_0" type="internal" x="606.28" y="923.08" incLanes=":55_3_0" intLanes=":55_7_0 :55_11_0 :55_11_1 :55_c0_0 :55_c1_0"/>
    <junction id=":55_16_0" type="internal" x="588.37" y="918.36" incLanes=":55_5_0" intLanes=":55_1_0 :55_2_0 :55_7_0 :55_8_0 :55_9_0 :55_10_0 :55_c1_0 :55_c2_0"/>
    <junction id=":55_17_0" type="internal" x="601.77" y="917.87" incLanes=":55_6_0" intLanes=":55_2_0 :55_10_0 :55_c1_0 :55_c2_0"/>
    <junction id=":55_18_0" type="internal" x="585.52" y="930.51" incLanes=":55_8_0" intLanes=":55_0_0 :55_1_0 :55_4_0 :55_5_0 :55_10_0 :55_11_0 :55_11_1 :55_c2_0 :55_c3_0"/>
    <junction id=":55_19_0" type="internal" x="584.88" y="921.43" incLanes=":55_9_0" intLanes=":55_1_0 :55_5_0 :55_c2_0 :55_c3_0"/>
    <junction id=":55_20_0" type="internal" x="601.95" y="918.02" incLanes=":55_10_0" intLanes=":55_1_0 :55_2_0 :55_5_0 :55_6_0 :55_7_0 :55_8_0 :55_c1_0 :55_c3_0"/>
    <junction id=":6_8_0" type="internal" x="828.88" y="534.51" incLanes=":6_2_0 7_1 7_2" intLanes=":6_4_0 :6_5_0 :6_6_0 :6_6_1 :6_c0_0 :6_c1_0"/>
    <junction id=":6_9_0" type="internal" x="822.14" y="533.19" incLanes=":6_3_0" intLanes=":6_6_0 :6_6_1 :6_c0_0 :6_c1_0"/>
    <junction id=":6_10_0" type="internal" x="825.16" y="544.31" incLanes=":6_4_0" intLanes=":6_0_0 :6_0_1 :6_2_0 :6_6_0 :6_6_1 :6_c1_0 :6_c2_0"/>
    <junction id=":6_11_0" type="internal" x="818.52" y="538.62" incLanes=":6_5_0" intLanes=":6_2_0 :6_c1_0 :6_c2_0"/>
    <junction id=":60_12_0" type="internal" x="1009.39" y="747.71" incLanes=":60_0_0" intLanes=":60_4_0 :60_8_0 :60_c0_0 :60_c3_0"/>
    <junction id=":60_13_0" type="internal" x="1000.62" y="743.08" incLanes=":60_1_0" intLanes=":60_4_0 :60_5_0 :60_8_0 :60_9_0 :60_10_0 :60_11_0 :60_c0_0 :60_c2_0"/>
    <junction id=":60_14_0" type="internal" x="1007.70" y="746.95" incLanes=":60_4_0" intLanes=":60_0_0 :60_1_0 :60_2_0 :60_7_0 :60_8_0 :60_11_0 :60_c1_0 :60_c3_0"/>
    <junction id=":60_15_0" type="internal" x="1000.42" y="742.04" incLanes=":60_5_0" intLanes=":60_1_0 :60_2_0 :60_7_0 :60_8_0 :60_9_0 :60_10_0 :60_c1_0 :60_c2_0"/>
    <junction id=":60_16_0" type="internal" x="1000.07" y="732.54" incLanes=":60_6_0" intLanes=":60_2_0 :60_10_0 :60_c1_0 :60_c2_0"/>
    <junction id=":60_17_0" type="internal" x="1015.38" y="741.81" incLanes=":60_7_0" intLanes=":60_2_0 :60_3_0 :60_4_0 :60_5_0 :60_10_0 :60_11_0 :60_c0_0 :60_c2_0"/>
    <junction id=":60_18_0" type="internal" x="1007.75" y="746.98" incLanes=":60_8_0" intLanes=":60_0_0 :60_1_0 :60_4_0 :60_5_0 :60_10_0 :60_11_0 :60_c2_0 :60_c3_0"/>
    <junction id=":60_19_0" type="internal" x="1000.60" y="743.00" incLanes=":60_9_0" intLanes=":60_1_0 :60_5_0 :60_c2_0 :60_c3_0"/>
    <junction id=":60_20_0" type="internal" x="1000.35" y="732.26" incLanes=":60_10_0" intLanes=":60_1_0 :60_2_0 :60_5_0 :60_6_0 :60_7_0 :60_8_0 :60_c1_0 :60_c3_0"/>
    <junction id=":60_21_0" type="internal" x="1015.16" y="742.08" incLanes=":60_11_0" intLanes=":60_1_0 :60_2_0 :60_3_0 :60_4_0 :60_7_0 :60_8_0 :60_c0_0 :60_c3_0"/>
    <junction id=":68_7_0" type="internal" x="414.49" y="559.38" incLanes=":68_2_0 -93_1" intLanes=":68_4_0 :68_5_0 :68_6_0 :68_c0_0 :68_c1_0"/>
    <junction id=":68_8_0" type="internal" x="418.03" y="548.06" incLanes=":68_5_0" intLanes=":68_2_0 :68_c1_0 :68_c2_0"/>
    <junction id=":77_8_0" type="internal" x="520.38" y="850.68" incLanes=":77_0_0" intLanes=":77_4_0 :77_4_1 :77_c0_0 :77_c2_0"/>
    <junction id=":77_8_1" type="internal" x="517.05" y="848.90" incLanes=":77_0_1" intLanes=":77_4_0 :77_4_1 :77_c0_0 :77_c2_0"/>
    <junction id=":81_13_0" type="internal" x="456.79" y="961.09" incLanes=":81_0_0" intLanes=":81_4_0 :81_8_0 :81_c0_0 :81_c3_0"/>
    <junction id=":81_14_0" type="internal" x="463.31" y="942.36" incLanes=":81_1_0" intLanes=":81_4_0 :81_5_0 :81_8_0 :81_9_0 :81_10_0 :81_10_1 :81_12_0 :81_c0_0 :81_c2_0"/>
    <junction id=":81_15_0" type="internal" x="464.76" y="964.34" incLanes=":81_2_0 98_1" intLanes=":81_4_0 :81_5_0 :81_6_0 :81_7_0 :81_10_0 :81_10_1 :81_12_0 :81_c0_0 :81_c1_0"/>
    <junction id=":81_16_0" type="internal" x="474.65" y="958.46" incLanes=":81_3_0" intLanes=":81_7_0 :81_12_0 :81_c0_0 :81_c1_0"/>
    <junction id=":81_17_0" type="internal" x="473.50" y="954.39" incLanes=":81_5_0 -102_1 -102_2" intLanes=":81_1_0 :81_2_0 :81_7_0 :81_8_0 :81_9_0 :81_10_0 :81_10_1 :81_c1_0 :81_c2_0"/>
    <junction id=":81_18_0" type="internal" x="471.33" y="948.48" incLanes=":81_6_0" intLanes=":81_2_0 :81_10_0 :81_10_1 :81_c1_0 :81_c2_0"/>
    <junction id=":81_19_0" type="internal" x="468.51" y="964.98" incLanes=":81_7_0" intLanes=":81_2_0 :81_3_0 :81_4_0 :81_5_0 :81_10_0 :81_10_1 :81_12_0 :81_c0_0 :81_c2_0"/>
    <junction id=":81_20_0" type="internal" x="465.28" y="944.17" incLanes=":81_8_0 -110_1" intLanes=":81_0_0 :81_1_0 :81_4_0 :81_5_0 :81_10_0 :81_10_1 :81_12_0 :81_c2_0 :81_c3_0"/>
    <junction id=":81_21_0" type="internal" x="462.73" y="942.05" incLanes=":81_9_0" intLanes=":81_1_0 :81_5_0 :81_c2_0 :81_c3_0"/>
    <junction id=":81_22_0" type="internal" x="454.89" y="956.78" incLanes=":81_12_0 82_1" intLanes=":81_1_0 :81_2_0 :81_3_0 :81_4_0 :81_7_0 :81_8_0 :81_c0_0 :81_c3_0"/>
    <junction id=":83_3_0" type="internal" x="929.97" y="657.20" incLanes=":83_1_1" intLanes=":83_c0_0"/>
    <junction id=":85_14_0" type="internal" x="1118.09" y="811.63" incLanes=":85_2_0" intLanes=":85_5_0 :85_5_1 :85_7_0 :85_10_0 :85_11_0 :85_12_0 :85_13_0 :85_c0_0 :85_c2_0"/>
    <junction id=":85_15_0" type="internal" x="1114.36" y="830.04" incLanes=":85_3_0 378_1" intLanes=":85_5_0 :85_5_1 :85_7_0 :85_8_0 :85_9_0 :85_12_0 :85_13_0 :85_c0_0 :85_c1_0"/>
    <junction id=":85_16_0" type="internal" x="1120.14" y="830.33" incLanes=":85_4_0" intLanes=":85_9_0 :85_13_0 :85_c0_0 :85_c1_0"/>
    <junction id=":85_17_0" type="internal" x="1117.35" y="827.64" incLanes=":85_5_0 86_1" intLanes=":85_0_0 :85_0_1 :85_2_0 :85_3_0 :85_9_0 :85_10_0 :85_13_0 :85_c1_0 :85_c3_0"/>
    <junction id=":85_17_1" type="internal" x="1116.13" y="824.42" incLanes=":85_5_1 86_1" intLanes=":85_0_0 :85_0_1 :85_2_0 :85_3_0 :85_9_0 :85_10_0 :85_13_0 :85_c1_0 :85_c3_0"/>
    <junction id=":85_18_0" type="internal" x="1126.74" y="823.79" incLanes=":85_7_0 86_1" intLanes=":85_2_0 :85_3_0 :85_9_0 :85_10_0 :85_11_0 :85_12_0 :85_c1_0 :85_c2_0"/>
    <junction id=":85_19_0" type="internal" x="1126.29" y="817.51" incLanes=":85_8_0" intLanes=":85_3_0 :85_12_0 :85_c1_0 :85_c2_0"/>
    <junction id=":85_20_0" type="internal" x="1118.32" y="816.89" incLanes=":85_10_0 -262_1 -262_2" intLanes=":85_0_0 :85_0_1 :85_2_0 :85_5_0 :85_5_1 :85_7_0 :85_12_0 :85_13_0 :85_c2_0 :85_c3_0"/>
    <junction id=":85_21_0" type="internal" x="1117.94" y="811.55" incLanes=":85_11_0" intLanes=":85_2_0 :85_7_0 :85_c2_0 :85_c3_0"/>
    <junction id=":85_22_0" type="internal" x="1126.75" y="821.30" incLanes=":85_12_0" intLanes=":85_2_0 :85_3_0 :85_7_0 :85_8_0 :85_9_0 :85_10_0 :85_c1_0 :85_c3_0"/>
    <junction id=":87_6_0" type="internal" x="941.57" y="893.99" incLanes=":87_1_0 -264_1 -264_2" intLanes=":87_3_0 :87_4_0 :87_5_0 :87_c0_0 :87_c1_0"/>
    <junction id=":87_7_0" type="internal" x="937.81" y="891.39" incLanes=":87_2_0" intLanes=":87_5_0 :87_c0_0 :87_c1_0"/>
    <junction id=":87_8_0" type="internal" x="936.93" y="902.77" incLanes=":87_3_0" intLanes=":87_0_0 :87_1_0 :87_5_0 :87_c1_0 :87_c2_0"/>
    <junction id=":87_9_0" type="internal" x="930.92" y="898.36" incLanes=":87_4_0" intLanes=":87_1_0 :87_c1_0 :87_c2_0"/>
    <junction id=":92_13_0" type="internal" x="334.00" y="445.04" incLanes=":92_0_0" intLanes=":92_5_0 :92_9_0 :92_c0_0 :92_c3_0"/>
    <junction id=":92_14_0" type="internal" x="340.27" y="443.60" incLanes=":92_3_0 -232_1" intLanes=":92_5_0 :92_6_0 :92_7_0 :92_8_0 :92_11_0 :92_12_0 :92_c0_0 :92_c1_0"/>
    <junction id=":92_15_0" type="internal" x="344.03" y="442.68" incLanes=":92_4_0" intLanes=":92_8_0 :92_12_0 :92_c0_0 :92_c1_0"/>
    <junction id=":92_16_0" type="internal" x="344.12" y="436.23" incLanes=":92_6_0 -230_1" intLanes=":92_1_0 :92_1_1 :92_3_0 :92_8_0 :92_9_0 :92_10_0 :92_11_0 :92_c1_0 :92_c2_0"/>
    <junction id=":92_17_0" type="internal" x="343.64" y="433.13" incLanes=":92_7_0" intLanes=":92_3_0 :92_11_0 :92_c1_0 :92_c2_0"/>
    <junction id=":92_18_0" type="internal" x="338.08" y="433.91" incLanes=":92_9_0 93_1 93_2" intLanes=":92_0_0 :92_1_0 :92_1_1 :92_5_0 :92_6_0 :92_11_0 :92_12_0 :92_c2_0 :92_c3_0"/>
    <junction id=":92_19_0" type="internal" x="343.74" y="433.77" incLanes=":92_11_0" intLanes=":92_1_0 :92_1_1 :92_3_0 :92_6_0 :92_7_0 :92_8_0 :92_9_0 :92_c1_0 :92_c3_0"/>
    <junction id=":92_20_0" type="internal" x="332.69" y="440.61" incLanes=":92_12_0 -226_1" intLanes=":92_1_0 :92_1_1 :92_3_0 :92_4_0 :92_5_0 :92_8_0 :92_9_0 :92_c0_0 :92_c3_0"/>

    <connection from="-102" to="-98" fromLane="1" toLane="1" via=":81_9_0" tl="81" linkIndex="9" dir="r" state="o"/>
    <connection from="-102" to="-82" fromLane="1" toLane="1" via=":81_10_0" tl="81" linkIndex="10" dir="s" state="o"/>
    <connection from="-102" to="-82" fromLane="2" toLane="2" via=":81_10_1" tl="81" linkIndex="11" dir="s" state="o"/>
    <connection from="-102" to="110" fromLane="2" toLane="2" via=":81_12_0" tl="81" linkIndex="12" dir="l" state="o"/>
    <connection from="-11" to="3" fromLane="1" toLane="1" via=":1_11_0" tl="1" linkIndex="11" dir="r" state="o"/>
    <connection from="-11" to="7" fromLane="1" toLane="1" via=":1_12_0" tl="1" linkIndex="12" dir="s" state="o"/>
    <connection from="-11" to="7" fromLane="2" toLane="2" via=":1_12_1" tl="1" linkIndex="13" dir="s" state="o"/>
    <connection from="-11" to="21" fromLane="2" toLane="2" via=":1_14_0" tl="1" linkIndex="14" dir="l" state="o"/>
    <connection from="-110" to="102" fromLane="1" toLane="1" via=":81_0_0" tl="81" linkIndex="0" dir="r" state="o"/>
    <connection from="-110" to="-98" fromLane="1" toLane="1" via=":81_1_0" tl="81" linkIndex="1" dir="L" state="o"/>
    <connection from="-110" to="-82" fromLane="1" toLane="2" via=":81_2_0" tl="81" linkIndex="2" dir="l" state="o"/>
    <connection from="-116" to="-84" fromLane="1" toLane="1" via=":83_1_0" dir="r" state="m"/>
    <connection from="-116" to="-84" fromLane="2" toLane="2" via=":83_1_1" dir="r" state="m"/>
    <connection from="-21" to="11" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="-21" to="3" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="o"/>
    <connection from="-21" to="3" fromLane="2" toLane="2" via=":1_1_1" tl="1" linkIndex="2" dir="s" state="o"/>
    <connection from="-21" to="7" fromLane="2" toLane="2" via=":1_3_0" tl="1" linkIndex="3" dir="l" state="o"/>
    <connection from="-223" to="-42" fromLane="1" toLane="1" via=":24_2_0" tl="24" linkIndex="2" dir="r" state="o"/>
    <connection from="-223" to="-25" fromLane="2" toLane="1" via=":24_3_0" tl="24" linkIndex="3" dir="s" state="o"/>
    <connection from="-226" to="-93" fromLane="1" toLane="1" via=":92_4_0" tl="92" linkIndex="4" dir="r" state="o"/>
    <connection from="-226" to="230" fromLane="1" toLane="1" via=":92_5_0" tl="92" linkIndex="5" dir="s" state="o"/>
    <connection from="-226" to="232" fromLane="2" toLane="2" via=":92_6_0" tl="92" linkIndex="6" dir="l" state="o"/>
    <connection from="-23" to="25" fromLane="1" toLane="1" via=":2_8_0" tl="2" linkIndex="8" dir="r" state="o"/>
    <connection from="-23" to="-3" fromLane="1" toLane="1" via=":2_9_0" tl="2" linkIndex="9" dir="s" state="o"/>
    <connection from="-23" to="41" fromLane="2" toLane="2" via=":2_10_0" tl="2" linkIndex="10" dir="l" state="o"/>
    <connection from="-230" to="232" fromLane="1" toLane="1" via=":92_10_0" tl="92" linkIndex="10" dir="s" state="o"/>
    <connection from="-230" to="226" fromLane="1" toLane="1" via=":92_11_0" tl="92" linkIndex="11" dir="L" state="o"/>
    <connection from="-230" to="-93" fromLane="1" toLane="1" via=":92_12_0" tl="92" linkIndex="12" dir="l" state="o"/>
    <connection from="-232" to="226" fromLane="1" toLane="1" via=":92_7_0" tl="92" linkIndex="7" dir="r" state="o"/>
    <connection from="-232" to="-93" fromLane="1" toLane="1" via=":92_8_0" tl="92" linkIndex="8" dir="s" state="o"/>
    <connection from="-232" to="230" fromLane="1" toLane="1" via=":92_9_0" tl="92" linkIndex="9" dir="L" state="o"/>
    <connection from="-234" to="-74" fromLane="1" toLane="1" via=":45_10_0" tl="45" linkIndex="10" dir="r" state="o"/>
    <connection from="-234" to="-46" fromLane="1" toLane="2" via=":45_11_0" tl="45" linkIndex="11" dir="R" state="o"/>
    <connection from="-234" to="236" fromLane="1" toLane="2" via=":45_12_0" tl="45" linkIndex="12" dir="l" state="o"/>
    <connection from="-236" to="234" fromLane="1" toLane="1" via=":45_0_0" tl="45" linkIndex="0" dir="r" state="o"/>
    <connection from="-236" to="-74" fromLane="1" toLane="1" via=":45_1_0" tl="45" linkIndex="1" dir="s" state="o"/>
    <connection from="-236" to="-46" fromLane="1" toLane="2" via=":45_2_0" tl="45" linkIndex="2" dir="l" state="o"/>
    <connection from="-238" to="246" fromLane="1" toLane="1" via=":101_0_0" tl="101" linkIndex="0" dir="s" state="o"/>
    <connection from="-238" to="246" fromLane="2" toLane="2" via=":101_0_1" tl="101" linkIndex="1" dir="s" state="o"/>
    <connection from="-238" to="240" fromLane="2" toLane="1" via=":101_2_0" tl="101" linkIndex="2" dir="L" state="o"/>
    <connection from="-238" to="-102" fromLane="2" toLane="2" via=":101_3_0" tl="101" linkIndex="3" dir="l" state="o"/>
    <connection from="-240" to="-102" fromLane="1" toLane="1" via=":101_7_0" tl="101" linkIndex="7" dir="r" state="o"/>
    <connection from="-240" to="238" fromLane="1" toLane="1" via=":101_8_0" tl="101" linkIndex="8" dir="s" state="o"/>
    <connection from="-240" to="246" fromLane="1" toLane="2" via=":101_9_0" tl="101" linkIndex="9" dir="l" state="o"/>
    <connection from="-246" to="240" fromLane="1" toLane="1" via=":101_10_0" tl="101" linkIndex="10" dir="r" state="o"/>
    <connection from="-246" to="-102" fromLane="1" toLane="2" via=":101_11_0" tl="101" linkIndex="11" dir="R" state="o"/>
    <connection from="-246" to="238" fromLane="2" toLane="1" via=":101_12_0" tl="101" linkIndex="12" dir="s" state="o"/>
    <connection from="-248" to="-110" fromLane="1" toLane="1" via=":109_0_0" tl="109" linkIndex="0" dir="s" state="o"/>
    <connection from="-248" to="-234" fromLane="2" toLane="1" via=":109_1_0" tl="109" linkIndex="1" dir="l" state="o"/>
    <connection from="-25" to="-3" fromLane="1" toLane="1" via=":2_4_0" tl="2" linkIndex="4" dir="r" state="o"/>
    <connection from="-25" to="41" fromLane="1" toLane="1" via=":2_5_0" tl="2" linkIndex="5" dir="s" state="o"/>
    <connection from="-25" to="41" fromLane="1" toLane="2" via=":2_5_1" tl="2" linkIndex="6" dir="s" state="o"/>
    <connection from="-25" to="23" fromLane="1" toLane="2" via=":2_7_0" tl="2" linkIndex="7" dir="l" state="o"/>
    <connection from="-250" to="-116" fromLane="1" toLane="1" via=":115_0_0" dir="r" state="m"/>
    <connection from="-250" to="258" fromLane="1" toLane="2" via=":115_1_0" dir="l" state="m"/>
    <connection from="-258" to="250" fromLane="1" toLane="1" via=":115_2_0" dir="r" state="m"/>
    <connection from="-258" to="-116" fromLane="1" toLane="2" via=":115_3_0" dir="l" state="m"/>
    <connection from="-262" to="-86" fromLane="1" toLane="1" via=":85_0_0" tl="85" linkIndex="0" dir="s" state="o"/>
    <connection from="-262" to="-86" fromLane="2" toLane="2" via=":85_0_1" tl="85" linkIndex="1" dir="s" state="o"/>
    <connection from="-262" to="-378" fromLane="2" toLane="1" via=":85_2_0" tl="85" linkIndex="2" dir="L" state="o"/>
    <connection from="-262" to="425" fromLane="2" toLane="2" via=":85_3_0" tl="85" linkIndex="3" dir="l" state="o"/>
    <connection from="-264" to="-96" fromLane="1" toLane="1" via=":87_4_0" tl="87" linkIndex="4" dir="r" state="o"/>
    <connection from="-264" to="-88" fromLane="2" toLane="1" via=":87_5_0" tl="87" linkIndex="5" dir="s" state="o"/>
    <connection from="-265" to="267" fromLane="1" toLane="1" via=":222_5_0" dir="r" state="m"/>
    <connection from="-265" to="-223" fromLane="1" toLane="2" via=":222_6_0" dir="l" state="m"/>
    <connection from="-267" to="-223" fromLane="1" toLane="1" via=":222_2_0" dir="s" state="M"/>
    <connection from="-267" to="-223" fromLane="2" toLane="2" via=":222_2_1" dir="s" state="M"/>
    <connection from="-267" to="265" fromLane="2" toLane="1" via=":222_4_0" dir="l" state="m"/>
    <connection from="-276" to="-265" fromLane="1" toLane="1" via=":225_3_0" dir="r" state="m"/>
    <connection from="-276" to="-226" fromLane="2" toLane="2" via=":225_4_0" dir="l" state="m"/>
    <connection from="-278" to="-230" fromLane="1" toLane="1" via=":229_9_0" tl="229" linkIndex="9" dir="r" state="o"/>
    <connection from="-278" to="332" fromLane="1" toLane="1" via=":229_10_0" tl="229" linkIndex="10" dir="s" state="o"/>
    <connection from="-278" to="292" fromLane="1" toLane="1" via=":229_11_0" tl="229" linkIndex="11" dir="L" state="o"/>
    <connection from="-278" to="284" fromLane="1" toLane="1" via=":229_12_0" tl="229" linkIndex="12" dir="l" state="o"/>
    <connection from="-284" to="278" fromLane="1" toLane="1" via=":229_13_0" tl="229" linkIndex="13" dir="r" state="o"/>
    <connection from="-284" to="-230" fromLane="1" toLane="1" via=":229_14_0" tl="229" linkIndex="14" dir="s" state="o"/>
    <connection from="-284" to="332" fromLane="1" toLane="1" via=":229_15_0" tl="229" linkIndex="15" dir="L" state="o"/>
    <connection from="-284" to="292" fromLane="1" toLane="1" via=":229_16_0" tl="229" linkIndex="16" dir="l" state="o"/>
    <connection from="-292" to="284" fromLane="1" toLane="1" via=":229_17_0" tl="229" linkIndex="17" dir="r" state="o"/>
    <connection from="-292" to="278" fromLane="1" toLane="1" via=":229_18_0" tl="229" linkIndex="18" dir="R" state="o"/>
    <connection from="-292" to="-230" fromLane="1" toLane="1" via=":229_19_0" tl="229" linkIndex="19" dir="s" state="o"/>
    <connection from="-292" to="332" fromLane="1" toLane="1" via=":229_20_0" tl="229" linkIndex="20" dir="l" state="o"/>
    <connection from="-3" to="7" fromLane="1" toLane="1" via=":1_7_0" tl="1" linkIndex="7" dir="r" state="o"/>
    <connection from="-3" to="21" fromLane="1" toLane="1" via=":1_8_0" tl="1" linkIndex="8" dir="s" state="o"/>
    <connection from="-3" to="21" fromLane="1" toLane="2" via=":1_8_1" tl="1" linkIndex="9" dir="s" state="o"/>
    <connection from="-3" to="11" fromLane="1" toLane="1" via=":1_10_0" tl="1" linkIndex="10" dir="l" state="o"/>
    <connection from="-332" to="292" fromLane="1" toLane="1" via=":229_0_0" tl="229" linkIndex="0" dir="r" state="o"/>
    <connection from="-332" to="284" fromLane="1" toLane="1" via=":229_1_0" tl="229" linkIndex="1" dir="R" state="o"/>
    <connection from="-332" to="278" fromLane="1" toLane="1" via=":229_2_0" tl="229" linkIndex="2" dir="s" state="o"/>
    <connection from="-332" to="278" fromLane="1" toLane="2" via=":229_2_1" tl="229" linkIndex="3" dir="s" state="o"/>
    <connection from="-332" to="-230" fromLane="1" toLane="1" via=":229_4_0" tl="229" linkIndex="4" dir="l" state="o"/>
    <connection from="-334" to="-232" fromLane="1" toLane="1" via=":231_2_0" tl="231" linkIndex="2" dir="s" state="o"/>
    <connection from="-334" to="336" fromLane="2" toLane="2" via=":231_3_0" tl="231" linkIndex="3" dir="l" state="o"/>
    <connection from="-336" to="334" fromLane="1" toLane="1" via=":231_4_0" tl="231" linkIndex="4" dir="r" state="o"/>
    <connection from="-336" to="-232" fromLane="2" toLane="1" via=":231_5_0" tl="231" linkIndex="5" dir="l" state="o"/>
    <connection from="-337" to="-44" fromLane="1" toLane="1" via=":43_0_0" dir="r" state="M"/>
    <connection from="-337" to="-44" fromLane="2" toLane="2" via=":43_0_1" dir="r" state="M"/>
    <connection from="-340" to="-236" fromLane="1" toLane="1" via=":235_0_0" tl="235" linkIndex="0" dir="s" state="o"/>
    <connection from="-340" to="-264" fromLane="2" toLane="2" via=":235_1_0" tl="235" linkIndex="1" dir="l" state="o"/>
    <connection from="-342" to="-238" fromLane="1" toLane="1" via=":237_4_0" dir="r" state="m"/>
    <connection from="-342" to="344" fromLane="1" toLane="1" via=":237_5_0" dir="l" state="m"/>
    <connection from="-342" to="344" fromLane="2" toLane="2" via=":237_5_1" dir="l" state="m"/>
    <connection from="-344" to="342" fromLane="1" toLane="1" via=":237_0_0" dir="r" state="m"/>
    <connection from="-344" to="-238" fromLane="1" toLane="2" via=":237_1_0" dir="l" state="m"/>
    <connection from="-346" to="-246" fromLane="1" toLane="1" via=":245_1_0" dir="r" state="m"/>
    <connection from="-346" to="-246" fromLane="2" toLane="2" via=":245_1_1" dir="r" state="m"/>
    <connection from="-349" to="377" fromLane="1" toLane="1" via=":247_0_0" tl="247" linkIndex="0" dir="r" state="o"/>
    <connection from="-349" to="-248" fromLane="1" toLane="1" via=":247_1_0" tl="247" linkIndex="1" dir="s" state="o"/>
    <connection from="-349" to="-248" fromLane="1" toLane="2" via=":247_1_1" tl="247" linkIndex="2" dir="s" state="o"/>
    <connection from="-349" to="353" fromLane="1" toLane="1" via=":247_3_0" tl="247" linkIndex="3" dir="l" state="o"/>
    <connection from="-353" to="349" fromLane="1" toLane="1" via=":247_4_0" tl="247" linkIndex="4" dir="r" state="o"/>
    <connection from="-353" to="377" fromLane="1" toLane="1" via=":247_5_0" tl="247" linkIndex="5" dir="s" state="o"/>
    <connection from="-353" to="377" fromLane="1" toLane="2" via=":247_5_1" tl="247" linkIndex="6" dir="s" state="o"/>
    <connection from="-353" to="-248" fromLane="1" toLane="2" via=":247_7_0" tl="247" linkIndex="7" dir="L" state="o"/>
    <connection from="-377" to="-248" fromLane="1" toLane="1" via=":247_12_0" tl="247" linkIndex="12" dir="r" state="o"/>
    <connection from="-377" to="353" fromLane="1" toLane="1" via=":247_13_0" tl="247" linkIndex="13" dir="s" state="o"/>
    <connection from="-377" to="349" fromLane="2" toLane="2" via=":247_14_0" tl="247" linkIndex="14" dir="l" state="o"/>
    <connection from="-378" to="-250" fromLane="1" toLane="1" via=":249_10_0" dir="r" state="m"/>
    <connection from="-378" to="382" fromLane="1" toLane="1" via=":249_11_0" dir="s" state="M"/>
    <connection from="-378" to="390" fromLane="1" toLane="2" via=":249_12_0" dir="l" state="m"/>
    <connection from="-382" to="390" fromLane="1" toLane="1" via=":249_3_0" dir="r" state="m"/>
    <connection from="-382" to="378" fromLane="1" toLane="2" via=":249_4_0" dir="s" state="M"/>
    <connection from="-382" to="-250" fromLane="1" toLane="1" via=":249_5_0" dir="l" state="m"/>
    <connection from="-390" to="378" fromLane="1" toLane="1" via=":249_0_0" dir="r" state="m"/>
    <connection from="-390" to="-250" fromLane="1" toLane="1" via=":249_1_0" dir="s" state="m"/>
    <connection from="-390" to="382" fromLane="1" toLane="1" via=":249_2_0" dir="l" state="m"/>
    <connection from="-392" to="-258" fromLane="1" toLane="1" via=":257_0_0" tl="257" linkIndex="0" dir="r" state="o"/>
    <connection from="-392" to="-337" fromLane="1" toLane="1" via=":257_1_0" tl="257" linkIndex="1" dir="s" state="o"/>
    <connection from="-392" to="-337" fromLane="2" toLane="2" via=":257_1_1" tl="257" linkIndex="2" dir="s" state="o"/>
    <connection from="-392" to="416" fromLane="2" toLane="2" via=":257_3_0" tl="257" linkIndex="3" dir="l" state="o"/>
    <connection from="-41" to="23" fromLane="1" toLane="1" via=":2_11_0" tl="2" linkIndex="11" dir="r" state="o"/>
    <connection from="-41" to="25" fromLane="1" toLane="1" via=":2_12_0" tl="2" linkIndex="12" dir="s" state="o"/>
    <connection from="-41" to="25" fromLane="1" toLane="2" via=":2_12_1" tl="2" linkIndex="13" dir="s" state="o"/>
    <connection from="-41" to="-3" fromLane="1" toLane="1" via=":2_14_0" tl="2" linkIndex="14" dir="l" state="o"/>
    <connection from="-416" to="392" fromLane="1" toLane="1" via=":257_4_0" tl="257" linkIndex="4" dir="r" state="o"/>
    <connection from="-416" to="-258" fromLane="1" toLane="1" via=":257_5_0" tl="257" linkIndex="5" dir="s" state="o"/>
    <connection from="-416" to="-337" fromLane="2" toLane="2" via=":257_6_0" tl="257" linkIndex="6" dir="l" state="o"/>
    <connection from="-418" to="424" fromLane="1" toLane="1" via=":261_0_0" tl="261" linkIndex="0" dir="r" state="o"/>
    <connection from="-418" to="-262" fromLane="1" toLane="1" via=":261_1_0" tl="261" linkIndex="1" dir="s" state="o"/>
    <connection from="-418" to="-262" fromLane="2" toLane="2" via=":261_1_1" tl="261" linkIndex="2" dir="s" state="o"/>
    <connection from="-42" to="44" fromLane="1" toLane="1" via=":6_3_0" tl="6" linkIndex="3" dir="r" state="o"/>
    <connection from="-42" to="-7" fromLane="1" toLane="2" via=":6_4_0" tl="6" linkIndex="4" dir="l" state="o"/>
    <connection from="-424" to="-262" fromLane="1" toLane="1" via=":261_6_0" tl="261" linkIndex="6" dir="s" state="o"/>
    <connection from="-424" to="-262" fromLane="2" toLane="2" via=":261_6_1" tl="261" linkIndex="7" dir="s" state="o"/>
    <connection from="-424" to="418" fromLane="2" toLane="2" via=":261_8_0" tl="261" linkIndex="8" dir="l" state="o"/>
    <connection from="-425" to="262" fromLane="1" toLane="1" via=":85_4_0" tl="85" linkIndex="4" dir="r" state="o"/>
    <connection from="-425" to="-86" fromLane="1" toLane="1" via=":85_5_0" tl="85" linkIndex="5" dir="L" state="o"/>
    <connection from="-425" to="-86" fromLane="2" toLane="2" via=":85_5_1" tl="85" linkIndex="6" dir="L" state="o"/>
    <connection from="-425" to="-378" fromLane="2" toLane="1" via=":85_7_0" tl="85" linkIndex="7" dir="l" state="o"/>
    <connection from="-429" to="447" fromLane="1" toLane="1" via=":266_8_0" tl="266" linkIndex="8" dir="r" state="o"/>
    <connection from="-429" to="-267" fromLane="1" toLane="1" via=":266_9_0" tl="266" linkIndex="9" dir="s" state="o"/>
    <connection from="-429" to="-267" fromLane="1" toLane="2" via=":266_9_1" tl="266" linkIndex="10" dir="s" state="o"/>
    <connection from="-429" to="431" fromLane="1" toLane="2" via=":266_11_0" tl="266" linkIndex="11" dir="l" state="o"/>
    <connection from="-431" to="429" fromLane="1" toLane="1" via=":266_12_0" tl="266" linkIndex="12" dir="r" state="o"/>
    <connection from="-431" to="447" fromLane="1" toLane="1" via=":266_13_0" tl="266" linkIndex="13" dir="s" state="o"/>
    <connection from="-431" to="447" fromLane="1" toLane="2" via=":266_13_1" tl="266" linkIndex="14" dir="s" state="o"/>
    <connection from="-431" to="-267" fromLane="1" toLane="2" via=":266_15_0" tl="266" linkIndex="15" dir="l" state="o"/>
    <connection from="-44" to="-7" fromLane="1" toLane="1" via=":6_0_0" tl="6" linkIndex="0" dir="s" state="o"/>
    <connection from="-44" to="-7" fromLane="2" toLane="2" via=":6_0_1" tl="6" linkIndex="1" dir="s" state="o"/>
    <connection from="-44" to="42" fromLane="2" toLane="1" via=":6_2_0" tl="6" linkIndex="2" dir="l" state="o"/>
    <connection from="-447" to="-267" fromLane="1" toLane="1" via=":266_4_0" tl="266" linkIndex="4" dir="R" state="o"/>
    <connection from="-447" to="431" fromLane="1" toLane="1" via=":266_5_0" tl="266" linkIndex="5" dir="s" state="o"/>
    <connection from="-447" to="431" fromLane="2" toLane="2" via=":266_5_1" tl="266" linkIndex="6" dir="s" state="o"/>
    <connection from="-447" to="429" fromLane="2" toLane="2" via=":266_7_0" tl="266" linkIndex="7" dir="l" state="o"/>
    <connection from="-450" to="452" fromLane="1" toLane="1" via=":277_5_0" tl="277" linkIndex="5" dir="r" state="o"/>
    <connection from="-450" to="452" fromLane="2" toLane="2" via=":277_5_1" tl="277" linkIndex="6" dir="r" state="o"/>
    <connection from="-450" to="-278" fromLane="2" toLane="1" via=":277_7_0" tl="277" linkIndex="7" dir="l" state="o"/>
    <connection from="-452" to="-278" fromLane="1" toLane="1" via=":277_3_0" tl="277" linkIndex="3" dir="s" state="o"/>
    <connection from="-452" to="450" fromLane="1" toLane="1" via=":277_4_0" tl="277" linkIndex="4" dir="l" state="o"/>
    <connection from="-46" to="56" fromLane="1" toLane="1" via=":10_0_0" tl="10" linkIndex="0" dir="r" state="o"/>
    <connection from="-46" to="52" fromLane="1" toLane="1" via=":10_1_0" tl="10" linkIndex="1" dir="R" state="o"/>
    <connection from="-46" to="-11" fromLane="1" toLane="1" via=":10_2_0" tl="10" linkIndex="2" dir="s" state="o"/>
    <connection from="-46" to="-11" fromLane="2" toLane="2" via=":10_2_1" tl="10" linkIndex="3" dir="s" state="o"/>
    <connection from="-46" to="48" fromLane="2" toLane="1" via=":10_4_0" tl="10" linkIndex="4" dir="l" state="o"/>
    <connection from="-48" to="46" fromLane="1" toLane="1" via=":10_5_0" tl="10" linkIndex="5" dir="r" state="o"/>
    <connection from="-48" to="56" fromLane="1" toLane="1" via=":10_6_0" tl="10" linkIndex="6" dir="R" state="o"/>
    <connection from="-48" to="52" fromLane="1" toLane="1" via=":10_7_0" tl="10" linkIndex="7" dir="s" state="o"/>
    <connection from="-48" to="-11" fromLane="1" toLane="2" via=":10_8_0" tl="10" linkIndex="8" dir="l" state="o"/>
    <connection from="-52" to="-11" fromLane="1" toLane="1" via=":10_13_0" tl="10" linkIndex="13" dir="r" state="o"/>
    <connection from="-52" to="48" fromLane="1" toLane="1" via=":10_14_0" tl="10" linkIndex="14" dir="R" state="o"/>
    <connection from="-52" to="46" fromLane="2" toLane="1" via=":10_15_0" tl="10" linkIndex="15" dir="s" state="o"/>
    <connection from="-52" to="56" fromLane="2" toLane="1" via=":10_16_0" tl="10" linkIndex="16" dir="l" state="o"/>
    <connection from="-56" to="52" fromLane="1" toLane="1" via=":10_17_0" tl="10" linkIndex="17" dir="r" state="o"/>
    <connection from="-56" to="-11" fromLane="1" toLane="1" via=":10_18_0" tl="10" linkIndex="18" dir="s" state="o"/>
    <connection from="-56" to="48" fromLane="1" toLane="1" via=":10_19_0" tl="10" linkIndex="19" dir="L" state="o"/>
    <connection from="-56" to="46" fromLane="1" toLane="1" via=":10_20_0" tl="10" linkIndex="20" dir="l" state="o"/>
    <connection from="-57" to="-21" fromLane="1" toLane="1" via=":20_6_0" dir="r" state="m"/>
    <connection from="-57" to="61" fromLane="1" toLane="2" via=":20_7_0" dir="s" state="m"/>
    <connection from="-61" to="57" fromLane="1" toLane="1" via=":20_0_0" dir="s" state="M"/>
    <connection from="-61" to="57" fromLane="1" toLane="2" via=":20_0_1" dir="s" state="M"/>
    <connection from="-61" to="-21" fromLane="1" toLane="2" via=":20_2_0" dir="L" state="M"/>
    <connection from="-64" to="69" fromLane="1" toLane="1" via=":40_0_0" tl="40" linkIndex="0" dir="s" state="o"/>
    <connection from="-64" to="65" fromLane="2" toLane="2" via=":40_1_0" tl="40" linkIndex="1" dir="L" state="o"/>
    <connection from="-64" to="-41" fromLane="2" toLane="1" via=":40_2_0" tl="40" linkIndex="2" dir="l" state="o"/>
    <connection from="-65" to="-41" fromLane="1" toLane="1" via=":40_6_0" tl="40" linkIndex="6" dir="r" state="o"/>
    <connection from="-65" to="64" fromLane="1" toLane="2" via=":40_7_0" tl="40" linkIndex="7" dir="R" state="o"/>
    <connection from="-65" to="69" fromLane="1" toLane="1" via=":40_8_0" tl="40" linkIndex="8" dir="l" state="o"/>
    <connection from="-69" to="65" fromLane="1" toLane="1" via=":40_9_0" tl="40" linkIndex="9" dir="r" state="o"/>
    <connection from="-69" to="-41" fromLane="1" toLane="1" via=":40_10_0" tl="40" linkIndex="10" dir="R" state="o"/>
    <connection from="-69" to="64" fromLane="1" toLane="1" via=":40_11_0" tl="40" linkIndex="11" dir="s" state="o"/>
    <connection from="-69" to="64" fromLane="2" toLane="2" via=":40_11_1" tl="40" linkIndex="12" dir="s" state="o"/>
    <connection from="-7" to="21" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="r" state="o"/>
    <connection from="-7" to="11" fromLane="1" toLane="1" via=":1_5_0" tl="1" linkIndex="5" dir="s" state="o"/>
    <connection from="-7" to="3" fromLane="2" toLane="2" via=":1_6_0" tl="1" linkIndex="6" dir="l" state="o"/>
    <connection from="-74" to="82" fromLane="1" toLane="1" via=":55_0_0" tl="55" linkIndex="0" dir="s" state="o"/>
    <connection from="-74" to="78" fromLane="1" toLane="2" via=":55_1_0" tl="55" linkIndex="1" dir="L" state="o"/>
    <connection from="-74" to="-56" fromLane="1" toLane="1" via=":55_2_0" tl="55" linkIndex="2" dir="l" state="o"/>
    <connection from="-78" to="-56" fromLane="1" toLane="1" via=":55_6_0" tl="55" linkIndex="6" dir="r" state="o"/>
    <connection from="-78" to="74" fromLane="1" toLane="2" via=":55_7_0" tl="55" linkIndex="7" dir="s" state="o"/>
    <connection from="-78" to="82" fromLane="1" toLane="2" via=":55_8_0" tl="55" linkIndex="8" dir="l" state="o"/>
    <connection from="-82" to="78" fromLane="1" toLane="1" via=":55_9_0" tl="55" linkIndex="9" dir="r" state="o"/>
    <connection from="-82" to="-56" fromLane="1" toLane="1" via=":55_10_0" tl="55" linkIndex="10" dir="R" state="o"/>
    <connection from="-82" to="74" fromLane="1" toLane="1" via=":55_11_0" tl="55" linkIndex="11" dir="s" state="o"/>
    <connection from="-82" to="74" fromLane="2" toLane="2" via=":55_11_1" tl="55" linkIndex="12" dir="s" state="o"/>
    <connection from="-84" to="86" fromLane="1" toLane="1" via=":60_3_0" tl="60" linkIndex="3" dir="s" state="o"/>
    <connection from="-84" to="88" fromLane="2" toLane="1" via=":60_4_0" tl="60" linkIndex="4" dir="L" state="o"/>
    <connection from="-84" to="-61" fromLane="2" toLane="1" via=":60_5_0" tl="60" linkIndex="5" dir="l" state="o"/>
    <connection from="-86" to="88" fromLane="1" toLane="1" via=":60_0_0" tl="60" linkIndex="0" dir="r" state="o"/>
    <connection from="-86" to="-61" fromLane="1" toLane="1" via=":60_1_0" tl="60" linkIndex="1" dir="R" state="o"/>
    <connection from="-86" to="84" fromLane="2" toLane="1" via=":60_2_0" tl="60" linkIndex="2" dir="s" state="o"/>
    <connection from="-88" to="-61" fromLane="1" toLane="1" via=":60_9_0" tl="60" linkIndex="9" dir="r" state="o"/>
    <connection from="-88" to="84" fromLane="1" toLane="1" via=":60_10_0" tl="60" linkIndex="10" dir="R" state="o"/>
    <connection from="-88" to="86" fromLane="1" toLane="1" via=":60_11_0" tl="60" linkIndex="11" dir="l" state="o"/>
    <connection from="-91" to="-69" fromLane="1" toLane="1" via=":68_3_0" dir="r" state="m"/>
    <connection from="-91" to="93" fromLane="1" toLane="2" via=":68_4_0" dir="l" state="m"/>
    <connection from="-93" to="91" fromLane="1" toLane="1" via=":68_5_0" dir="r" state="m"/>
    <connection from="-93" to="-69" fromLane="1" toLane="2" via=":68_6_0" dir="s" state="M"/>
    <connection from="-96" to="-48" fromLane="1" toLane="1" via=":47_0_0" dir="s" state="m"/>
    <connection from="-96" to="-57" fromLane="1" toLane="1" via=":47_1_0" dir="l" state="m"/>
    <connection from="-97" to="-64" fromLane="1" toLane="1" via=":51_5_0" dir="r" state="m"/>
    <connection from="-97" to="-52" fromLane="1" toLane="2" via=":51_6_0" dir="l" state="m"/>
    <connection from="-98" to="-97" fromLane="1" toLane="1" via=":77_6_0" dir="s" state="m"/>
    <connection from="-98" to="-78" fromLane="1" toLane="1" via=":77_7_0" dir="l" state="m"/>
    <connection from="102" to="238" fromLane="1" toLane="1" via=":101_4_0" tl="101" linkIndex="4" dir="r" state="o"/>
    <connection from="102" to="246" fromLane="1" toLane="2" via=":101_5_0" tl="101" linkIndex="5" dir="L" state="o"/>
    <connection from="102" to="240" fromLane="1" toLane="1" via=":101_6_0" tl="101" linkIndex="6" dir="l" state="o"/>
    <connection from="11" to="48" fromLane="1" toLane="1" via=":10_9_0" tl="10" linkIndex="9" dir="r" state="o"/>
    <connection from="11" to="46" fromLane="1" toLane="1" via=":10_10_0" tl="10" linkIndex="10" dir="R" state="o"/>
    <connection from="11" to="56" fromLane="1" toLane="1" via=":10_11_0" tl="10" linkIndex="11" dir="s" state="o"/>
    <connection from="11" to="52" fromLane="1" toLane="1" via=":10_12_0" tl="10" linkIndex="12" dir="l" state="o"/>
    <connection from="110" to="-234" fromLane="1" toLane="1" via=":109_4_0" tl="109" linkIndex="4" dir="r" state="o"/>
    <connection from="110" to="248" fromLane="2" toLane="1" via=":109_5_0" tl="109" linkIndex="5" dir="s" state="o"/>
    <connection from="116" to="258" fromLane="1" toLane="1" via=":115_4_0" dir="r" state="m"/>
    <connection from="116" to="250" fromLane="1" toLane="1" via=":115_5_0" dir="l" state="m"/>
    <connection from="21" to="61" fromLane="1" toLane="1" via=":20_3_0" dir="s" state="M"/>
    <connection from="21" to="61" fromLane="2" toLane="2" via=":20_3_1" dir="s" state="M"/>
    <connection from="21" to="57" fromLane="2" toLane="2" via=":20_5_0" dir="l" state="m"/>
    <connection from="223" to="265" fromLane="1" toLane="1" via=":222_0_0" dir="r" state="m"/>
    <connection from="223" to="267" fromLane="1" toLane="1" via=":222_1_0" dir="s" state="M"/>
    <connection from="226" to="276" fromLane="1" toLane="1" via=":225_5_0" dir="r" state="m"/>
    <connection from="226" to="-265" fromLane="1" toLane="1" via=":225_6_0" dir="s" state="m"/>
    <connection from="23" to="-65" fromLane="1" toLane="1" via=":22_0_0" tl="22" linkIndex="0" dir="r" state="o"/>
    <connection from="23" to="-91" fromLane="2" toLane="1" via=":22_1_0" tl="22" linkIndex="1" dir="R" state="o"/>
    <connection from="230" to="332" fromLane="1" toLane="1" via=":229_5_0" tl="229" linkIndex="5" dir="r" state="o"/>
    <connection from="230" to="292" fromLane="1" toLane="1" via=":229_6_0" tl="229" linkIndex="6" dir="R" state="o"/>
    <connection from="230" to="284" fromLane="1" toLane="1" via=":229_7_0" tl="229" linkIndex="7" dir="s" state="o"/>
    <connection from="230" to="278" fromLane="1" toLane="2" via=":229_8_0" tl="229" linkIndex="8" dir="l" state="o"/>
    <connection from="232" to="336" fromLane="1" toLane="1" via=":231_0_0" tl="231" linkIndex="0" dir="r" state="o"/>
    <connection from="232" to="334" fromLane="2" toLane="1" via=":231_1_0" tl="231" linkIndex="1" dir="s" state="o"/>
    <connection from="234" to="248" fromLane="1" toLane="1" via=":109_2_0" tl="109" linkIndex="2" dir="r" state="o"/>
    <connection from="234" to="-110" fromLane="1" toLane="1" via=":109_3_0" tl="109" linkIndex="3" dir="l" state="o"/>
    <connection from="236" to="-264" fromLane="1" toLane="1" via=":235_4_0" tl="235" linkIndex="4" dir="r" state="o"/>
    <connection from="236" to="340" fromLane="1" toLane="1" via=":235_5_0" tl="235" linkIndex="5" dir="s" state="o"/>
    <connection from="236" to="340" fromLane="2" toLane="2" via=":235_5_1" tl="235" linkIndex="6" dir="s" state="o"/>
    <connection from="238" to="344" fromLane="1" toLane="1" via=":237_2_0" dir="r" state="m"/>
    <connection from="238" to="342" fromLane="1" toLane="2" via=":237_3_0" dir="l" state="m"/>
    <connection from="246" to="346" fromLane="1" toLane="1" via=":245_0_0" dir="l" state="M"/>
    <connection from="248" to="353" fromLane="1" toLane="1" via=":247_8_0" tl="247" linkIndex="8" dir="R" state="o"/>
    <connection from="248" to="349" fromLane="1" toLane="1" via=":247_9_0" tl="247" linkIndex="9" dir="s" state="o"/>
    <connection from="248" to="349" fromLane="1" toLane="2" via=":247_9_1" tl="247" linkIndex="10" dir="s" state="o"/>
    <connection from="248" to="377" fromLane="1" toLane="2" via=":247_11_0" tl="247" linkIndex="11" dir="l" state="o"/>
    <connection from="25" to="223" fromLane="1" toLane="1" via=":24_4_0" tl="24" linkIndex="4" dir="s" state="o"/>
    <connection from="25" to="-42" fromLane="2" toLane="1" via=":24_5_0" tl="24" linkIndex="5" dir="l" state="o"/>
    <connection from="250" to="382" fromLane="1" toLane="1" via=":249_6_0" dir="r" state="m"/>
    <connection from="250" to="390" fromLane="1" toLane="1" via=":249_7_0" dir="s" state="m"/>
    <connection from="250" to="390" fromLane="1" toLane="2" via=":249_7_1" dir="s" state="m"/>
    <connection from="250" to="378" fromLane="1" toLane="2" via=":249_9_0" dir="l" state="m"/>
    <connection from="258" to="-337" fromLane="1" toLane="1" via=":257_10_0" tl="257" linkIndex="10" dir="r" state="o"/>
    <connection from="258" to="416" fromLane="1" toLane="1" via=":257_11_0" tl="257" linkIndex="11" dir="s" state="o"/>
    <connection from="258" to="416" fromLane="2" toLane="2" via=":257_11_1" tl="257" linkIndex="12" dir="s" state="o"/>
    <connection from="258" to="392" fromLane="2" toLane="1" via=":257_13_0" tl="257" linkIndex="13" dir="l" state="o"/>
    <connection from="262" to="418" fromLane="1" toLane="1" via=":261_3_0" tl="261" linkIndex="3" dir="s" state="o"/>
    <connection from="262" to="418" fromLane="1" toLane="2" via=":261_3_1" tl="261" linkIndex="4" dir="s" state="o"/>
    <connection from="262" to="424" fromLane="1" toLane="1" via=":261_5_0" tl="261" linkIndex="5" dir="L" state="o"/>
    <connection from="264" to="340" fromLane="1" toLane="1" via=":235_2_0" tl="235" linkIndex="2" dir="r" state="o"/>
    <connection from="264" to="-236" fromLane="1" toLane="1" via=":235_3_0" tl="235" linkIndex="3" dir="l" state="o"/>
    <connection from="265" to="-226" fromLane="1" toLane="1" via=":225_0_0" dir="s" state="m"/>
    <connection from="265" to="-226" fromLane="1" toLane="2" via=":225_0_1" dir="s" state="m"/>
    <connection from="265" to="276" fromLane="1" toLane="1" via=":225_2_0" dir="l" state="m"/>
    <connection from="267" to="431" fromLane="1" toLane="1" via=":266_0_0" tl="266" linkIndex="0" dir="r" state="o"/>
    <connection from="267" to="429" fromLane="1" toLane="1" via=":266_1_0" tl="266" linkIndex="1" dir="s" state="o"/>
    <connection from="267" to="429" fromLane="1" toLane="2" via=":266_1_1" tl="266" linkIndex="2" dir="s" state="o"/>
    <connection from="267" to="447" fromLane="1" toLane="2" via=":266_3_0" tl="266" linkIndex="3" dir="L" state="o"/>
    <connection from="278" to="450" fromLane="1" toLane="1" via=":277_0_0" tl="277" linkIndex="0" dir="r" state="o"/>
    <connection from="278" to="452" fromLane="1" toLane="1" via=":277_1_0" tl="277" linkIndex="1" dir="s" state="o"/>
    <connection from="278" to="452" fromLane="2" toLane="2" via=":277_1_1" tl="277" linkIndex="2" dir="s" state="o"/>
    <connection from="284" to="-450" fromLane="1" toLane="1" via=":283_0_0" dir="l" state="M"/>
    <connection from="284" to="-450" fromLane="1" toLane="2" via=":283_0_1" dir="l" state="M"/>
    <connection from="292" to="-346" fromLane="1" toLane="1" via=":291_0_0" dir="s" state="M"/>
    <connection from="292" to="-346" fromLane="1" toLane="2" via=":291_0_1" dir="s" state="M"/>
    <connection from="3" to="41" fromLane="1" toLane="1" via=":2_0_0" tl="2" linkIndex="0" dir="r" state="o"/>
    <connection from="3" to="23" fromLane="1" toLane="1" via=":2_1_0" tl="2" linkIndex="1" dir="s" state="o"/>
    <connection from="3" to="23" fromLane="2" toLane="2" via=":2_1_1" tl="2" linkIndex="2" dir="s" state="o"/>
    <connection from="3" to="25" fromLane="2" toLane="2" via=":2_3_0" tl="2" linkIndex="3" dir="l" state="o"/>
    <connection from="337" to="416" fromLane="1" toLane="1" via=":257_7_0" tl="257" linkIndex="7" dir="r" state="o"/>
    <connection from="337" to="392" fromLane="1" toLane="1" via=":257_8_0" tl="257" linkIndex="8" dir="s" state="o"/>
    <connection from="337" to="-258" fromLane="1" toLane="1" via=":257_9_0" tl="257" linkIndex="9" dir="l" state="o"/>
    <connection from="346" to="-292" fromLane="1" toLane="1" via=":291_2_0" dir="s" state="M"/>
    <connection from="378" to="425" fromLane="1" toLane="1" via=":85_8_0" tl="85" linkIndex="8" dir="r" state="o"/>
    <connection from="378" to="262" fromLane="1" toLane="1" via=":85_9_0" tl="85" linkIndex="9" dir="s" state="o"/>
    <connection from="378" to="-86" fromLane="2" toLane="2" via=":85_10_0" tl="85" linkIndex="10" dir="l" state="o"/>
    <connection from="390" to="-425" fromLane="1" toLane="1" via=":389_0_0" dir="l" state="M"/>
    <connection from="390" to="-425" fromLane="2" toLane="2" via=":389_0_1" dir="l" state="M"/>
    <connection from="41" to="64" fromLane="1" toLane="1" via=":40_3_0" tl="40" linkIndex="3" dir="r" state="o"/>
    <connection from="41" to="69" fromLane="1" toLane="1" via=":40_4_0" tl="40" linkIndex="4" dir="L" state="o"/>
    <connection from="41" to="65" fromLane="2" toLane="2" via=":40_5_0" tl="40" linkIndex="5" dir="l" state="o"/>
    <connection from="42" to="-25" fromLane="1" toLane="1" via=":24_0_0" tl="24" linkIndex="0" dir="r" state="o"/>
    <connection from="42" to="223" fromLane="1" toLane="1" via=":24_1_0" tl="24" linkIndex="1" dir="l" state="o"/>
    <connection from="425" to="-390" fromLane="1" toLane="1" via=":389_2_0" dir="r" state="m"/>
    <connection from="44" to="337" fromLane="1" toLane="1" via=":43_2_0" dir="l" state="m"/>
    <connection from="450" to="-284" fromLane="1" toLane="1" via=":283_2_0" dir="r" state="m"/>
    <connection from="46" to="236" fromLane="1" toLane="1" via=":45_3_0" tl="45" linkIndex="3" dir="r" state="o"/>
    <connection from="46" to="234" fromLane="1" toLane="1" via=":45_4_0" tl="45" linkIndex="4" dir="L" state="o"/>
    <connection from="46" to="-74" fromLane="1" toLane="1" via=":45_5_0" tl="45" linkIndex="5" dir="l" state="o"/>
    <connection from="48" to="-57" fromLane="1" toLane="1" via=":47_5_0" dir="R" state="M"/>
    <connection from="48" to="96" fromLane="1" toLane="2" via=":47_6_0" dir="s" state="m"/>
    <connection from="52" to="97" fromLane="1" toLane="1" via=":51_0_0" dir="r" state="m"/>
    <connection from="52" to="-64" fromLane="1" toLane="2" via=":51_1_0" dir="s" state="M"/>
    <connection from="56" to="74" fromLane="1" toLane="1" via=":55_3_0" tl="55" linkIndex="3" dir="r" state="o"/>
    <connection from="56" to="82" fromLane="1" toLane="2" via=":55_4_0" tl="55" linkIndex="4" dir="s" state="o"/>
    <connection from="56" to="78" fromLane="1" toLane="2" via=":55_5_0" tl="55" linkIndex="5" dir="l" state="o"/>
    <connection from="57" to="96" fromLane="1" toLane="1" via=":47_2_0" dir="r" state="m"/>
    <connection from="57" to="96" fromLane="2" toLane="2" via=":47_2_1" dir="r" state="m"/>
    <connection from="57" to="-48" fromLane="2" toLane="1" via=":47_4_0" dir="s" state="M"/>
    <connection from="61" to="84" fromLane="1" toLane="1" via=":60_6_0" tl="60" linkIndex="6" dir="r" state="o"/>
    <connection from="61" to="86" fromLane="1" toLane="1" via=":60_7_0" tl="60" linkIndex="7" dir="L" state="o"/>
    <connection from="61" to="88" fromLane="2" toLane="1" via=":60_8_0" tl="60" linkIndex="8" dir="l" state="o"/>
    <connection from="64" to="-52" fromLane="1" toLane="1" via=":51_2_0" dir="s" state="M"/>
    <connection from="64" to="-52" fromLane="2" toLane="2" via=":51_2_1" dir="s" state="M"/>
    <connection from="64" to="97" fromLane="2" toLane="1" via=":51_4_0" dir="l" state="m"/>
    <connection from="65" to="-91" fromLane="1" toLane="1" via=":22_4_0" tl="22" linkIndex="4" dir="r" state="o"/>
    <connection from="65" to="-23" fromLane="2" toLane="2" via=":22_5_0" tl="22" linkIndex="5" dir="l" state="o"/>
    <connection from="69" to="93" fromLane="1" toLane="1" via=":68_0_0" dir="s" state="M"/>
    <connection from="69" to="93" fromLane="1" toLane="2" via=":68_0_1" dir="s" state="M"/>
    <connection from="69" to="91" fromLane="1" toLane="1" via=":68_2_0" dir="l" state="m"/>
    <connection from="7" to="42" fromLane="1" toLane="1" via=":6_5_0" tl="6" linkIndex="5" dir="r" state="o"/>
    <connection from="7" to="44" fromLane="1" toLane="1" via=":6_6_0" tl="6" linkIndex="6" dir="s" state="o"/>
    <connection from="7" to="44" fromLane="2" toLane="2" via=":6_6_1" tl="6" linkIndex="7" dir="s" state="o"/>
    <connection from="74" to="-46" fromLane="1" toLane="1" via=":45_6_0" tl="45" linkIndex="6" dir="r" state="o"/>
    <connection from="74" to="236" fromLane="1" toLane="1" via=":45_7_0" tl="45" linkIndex="7" dir="s" state="o"/>
    <connection from="74" to="236" fromLane="2" toLane="2" via=":45_7_1" tl="45" linkIndex="8" dir="s" state="o"/>
    <connection from="74" to="234" fromLane="2" toLane="1" via=":45_9_0" tl="45" linkIndex="9" dir="l" state="o"/>
    <connection from="78" to="98" fromLane="1" toLane="1" via=":77_0_0" dir="r" state="m"/>
    <connection from="78" to="98" fromLane="2" toLane="2" via=":77_0_1" dir="r" state="m"/>
    <connection from="78" to="-97" fromLane="2" toLane="1" via=":77_2_0" dir="l" state="m"/>
    <connection from="82" to="110" fromLane="1" toLane="1" via=":81_3_0" tl="81" linkIndex="3" dir="r" state="o"/>
    <connection from="82" to="102" fromLane="1" toLane="1" via=":81_4_0" tl="81" linkIndex="4" dir="s" state="o"/>
    <connection from="82" to="-98" fromLane="2" toLane="1" via=":81_5_0" tl="81" linkIndex="5" dir="l" state="o"/>
    <connection from="84" to="116" fromLane="1" toLane="1" via=":83_0_0" dir="l" state="M"/>
    <connection from="86" to="-378" fromLane="1" toLane="1" via=":85_11_0" tl="85" linkIndex="11" dir="r" state="o"/>
    <connection from="86" to="425" fromLane="1" toLane="2" via=":85_12_0" tl="85" linkIndex="12" dir="R" state="o"/>
    <connection from="86" to="262" fromLane="1" toLane="1" via=":85_13_0" tl="85" linkIndex="13" dir="s" state="o"/>
    <connection from="88" to="264" fromLane="1" toLane="1" via=":87_0_0" tl="87" linkIndex="0" dir="s" state="o"/>
    <connection from="88" to="-96" fromLane="1" toLane="1" via=":87_1_0" tl="87" linkIndex="1" dir="l" state="o"/>
    <connection from="91" to="-23" fromLane="1" toLane="1" via=":22_2_0" tl="22" linkIndex="2" dir="L" state="o"/>
    <connection from="91" to="-65" fromLane="1" toLane="1" via=":22_3_0" tl="22" linkIndex="3" dir="l" state="o"/>
    <connection from="93" to="230" fromLane="1" toLane="1" via=":92_0_0" tl="92" linkIndex="0" dir="r" state="o"/>
    <connection from="93" to="232" fromLane="1" toLane="1" via=":92_1_0" tl="92" linkIndex="1" dir="s" state="o"/>
    <connection from="93" to="232" fromLane="2" toLane="2" via=":92_1_1" tl="92" linkIndex="2" dir="s" state="o"/>
    <connection from="93" to="226" fromLane="2" toLane="1" via=":92_3_0" tl="92" linkIndex="3" dir="l" state="o"/>
    <connection from="96" to="-88" fromLane="1" toLane="1" via=":87_2_0" tl="87" linkIndex="2" dir="r" state="o"/>
    <connection from="96" to="264" fromLane="2" toLane="1" via=":87_3_0" tl="87" linkIndex="3" dir="l" state="o"/>
    <connection from="97" to="-78" fromLane="1" toLane="1" via=":77_3_0" dir="r" state="m"/>
    <connection from="97" to="98" fromLane="1" toLane="1" via=":77_4_0" dir="s" state="m"/>
    <connection from="97" to="98" fromLane="1" toLane="2" via=":77_4_1" dir="s" state="m"/>
    <connection from="98" to="-82" fromLane="1" toLane="1" via=":81_6_0" tl="81" linkIndex="6" dir="r" state="o"/>
    <connection from="98" to="110" fromLane="1" toLane="2" via=":81_7_0" tl="81" linkIndex="7" dir="R" state="o"/>
    <connection from="98" to="102" fromLane="2" toLane="1" via=":81_8_0" tl="81" linkIndex="8" dir="l" state="o"/>

    <connection from=":1_0" to="11" fromLane="0" toLane="1" via=":1_15_0" dir="r" state="m"/>
    <connection from=":1_15" to="11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_1" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_1" to="3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_3" to="7" fromLane="0" toLane="2" via=":1_16_0" dir="l" state="m"/>
    <connection from=":1_16" to="7" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_4" to="21" fromLane="0" toLane="1" via=":1_17_0" dir="r" state="m"/>
    <connection from=":1_17" to="21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_5" to="11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_6" to="3" fromLane="0" toLane="2" via=":1_18_0" dir="l" state="m"/>
    <connection from=":1_18" to="3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_7" to="7" fromLane="0" toLane="1" via=":1_19_0" dir="r" state="m"/>
    <connection from=":1_19" to="7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_8" to="21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_8" to="21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_10" to="11" fromLane="0" toLane="1" via=":1_20_0" dir="l" state="m"/>
    <connection from=":1_20" to="11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_11" to="3" fromLane="0" toLane="1" via=":1_21_0" dir="r" state="m"/>
    <connection from=":1_21" to="3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_12" to="7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_12" to="7" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_14" to="21" fromLane="0" toLane="2" via=":1_22_0" dir="l" state="m"/>
    <connection from=":1_22" to="21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":10_0" to="56" fromLane="0" toLane="1" via=":10_21_0" dir="r" state="m"/>
    <connection from=":10_21" to="56" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":10_1" to="52" fromLane="0" toLane="1" via=":10_22_0" dir="R" state="m"/>
    <connection from=":10_22" to="52" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":10_2" to="-11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_2" to="-11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":10_4" to="48" fromLane="0" toLane="1" via=":10_23_0" dir="l" state="m"/>
    <connection from=":10_23" to="48" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":10_5" to="46" fromLane="0" toLane="1" via=":10_24_0" dir="r" state="m"/>
    <connection from=":10_24" to="46" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":10_6" to="56" fromLane="0" toLane="1" via=":10_25_0" dir="R" state="m"/>
    <connection from=":10_25" to="56" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":10_7" to="52" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_8" to="-11" fromLane="0" toLane="2" via=":10_26_0" dir="l" state="m"/>
    <connection from=":10_26" to="-11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":10_9" to="48" fromLane="0" toLane="1" via=":10_27_0" dir="r" state="m"/>
    <connection from=":10_27" to="48" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":10_10" to="46" fromLane="0" toLane="1" via=":10_28_0" dir="R" state="m"/>
    <connection from=":10_28" to="46" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":10_11" to="56" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_12" to="52" fromLane="0" toLane="1" via=":10_29_0" dir="l" state="m"/>
    <connection from=":10_29" to="52" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":10_13" to="-11" fromLane="0" toLane="1" via=":10_30_0" dir="r" state="m"/>
    <connection from=":10_30" to="-11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":10_14" to="48" fromLane="0" toLane="1" via=":10_31_0" dir="R" state="m"/>
    <connection from=":10_31" to="48" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":10_15" to="46" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_16" to="56" fromLane="0" toLane="1" via=":10_32_0" dir="l" state="m"/>
    <connection from=":10_32" to="56" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":10_17" to="52" fromLane="0" toLane="1" via=":10_33_0" dir="r" state="m"/>
    <connection from=":10_33" to="52" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":10_18" to="-11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_19" to="48" fromLane="0" toLane="1" via=":10_34_0" dir="L" state="m"/>
    <connection from=":10_34" to="48" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":10_20" to="46" fromLane="0" toLane="1" via=":10_35_0" dir="l" state="m"/>
    <connection from=":10_35" to="46" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":101_0" to="246" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":101_0" to="246" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":101_2" to="240" fromLane="0" toLane="1" via=":101_13_0" dir="L" state="m"/>
    <connection from=":101_13" to="240" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":101_3" to="-102" fromLane="0" toLane="2" via=":101_14_0" dir="l" state="m"/>
    <connection from=":101_14" to="-102" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":101_4" to="238" fromLane="0" toLane="1" via=":101_15_0" dir="r" state="m"/>
    <connection from=":101_15" to="238" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":101_5" to="246" fromLane="0" toLane="2" via=":101_16_0" dir="L" state="m"/>
    <connection from=":101_16" to="246" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":101_6" to="240" fromLane="0" toLane="1" via=":101_17_0" dir="l" state="m"/>
    <connection from=":101_17" to="240" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":101_7" to="-102" fromLane="0" toLane="1" via=":101_18_0" dir="r" state="m"/>
    <connection from=":101_18" to="-102" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":101_8" to="238" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":101_9" to="246" fromLane="0" toLane="2" via=":101_19_0" dir="l" state="m"/>
    <connection from=":101_19" to="246" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":101_10" to="240" fromLane="0" toLane="1" via=":101_20_0" dir="r" state="m"/>
    <connection from=":101_20" to="240" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":101_11" to="-102" fromLane="0" toLane="2" via=":101_21_0" dir="R" state="m"/>
    <connection from=":101_21" to="-102" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":101_12" to="238" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":109_0" to="-110" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":109_1" to="-234" fromLane="0" toLane="1" via=":109_6_0" dir="l" state="m"/>
    <connection from=":109_6" to="-234" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":109_2" to="248" fromLane="0" toLane="1" via=":109_7_0" dir="r" state="m"/>
    <connection from=":109_7" to="248" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":109_3" to="-110" fromLane="0" toLane="1" via=":109_8_0" dir="l" state="m"/>
    <connection from=":109_8" to="-110" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":109_4" to="-234" fromLane="0" toLane="1" via=":109_9_0" dir="r" state="m"/>
    <connection from=":109_9" to="-234" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":109_5" to="248" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":115_0" to="-116" fromLane="0" toLane="1" via=":115_6_0" dir="r" state="m"/>
    <connection from=":115_6" to="-116" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":115_1" to="258" fromLane="0" toLane="2" via=":115_7_0" dir="l" state="m"/>
    <connection from=":115_7" to="258" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":115_2" to="250" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":115_3" to="-116" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":115_4" to="258" fromLane="0" toLane="1" via=":115_8_0" dir="r" state="m"/>
    <connection from=":115_8" to="258" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":115_5" to="250" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_0" to="41" fromLane="0" toLane="1" via=":2_15_0" dir="r" state="m"/>
    <connection from=":2_15" to="41" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_1" to="23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_1" to="23" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2_3" to="25" fromLane="0" toLane="2" via=":2_16_0" dir="l" state="m"/>
    <connection from=":2_16" to="25" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":2_4" to="-3" fromLane="0" toLane="1" via=":2_17_0" dir="r" state="m"/>
    <connection from=":2_17" to="-3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_5" to="41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_5" to="41" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2_7" to="23" fromLane="0" toLane="2" via=":2_18_0" dir="l" state="m"/>
    <connection from=":2_18" to="23" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":2_8" to="25" fromLane="0" toLane="1" via=":2_19_0" dir="r" state="m"/>
    <connection from=":2_19" to="25" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_9" to="-3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_10" to="41" fromLane="0" toLane="2" via=":2_20_0" dir="l" state="m"/>
    <connection from=":2_20" to="41" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":2_11" to="23" fromLane="0" toLane="1" via=":2_21_0" dir="r" state="m"/>
    <connection from=":2_21" to="23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_12" to="25" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_12" to="25" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2_14" to="-3" fromLane="0" toLane="1" via=":2_22_0" dir="l" state="m"/>
    <connection from=":2_22" to="-3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":20_0" to="57" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":20_0" to="57" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":20_2" to="-21" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":20_3" to="61" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":20_3" to="61" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":20_5" to="57" fromLane="0" toLane="2" via=":20_8_0" dir="l" state="m"/>
    <connection from=":20_8" to="57" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":20_6" to="-21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":20_7" to="61" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":22_0" to="-65" fromLane="0" toLane="1" via=":22_6_0" dir="r" state="m"/>
    <connection from=":22_6" to="-65" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":22_1" to="-91" fromLane="0" toLane="1" via=":22_7_0" dir="R" state="m"/>
    <connection from=":22_7" to="-91" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":22_2" to="-23" fromLane="0" toLane="1" via=":22_8_0" dir="L" state="m"/>
    <connection from=":22_8" to="-23" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":22_3" to="-65" fromLane="0" toLane="1" via=":22_9_0" dir="l" state="m"/>
    <connection from=":22_9" to="-65" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":22_4" to="-91" fromLane="0" toLane="1" via=":22_10_0" dir="r" state="m"/>
    <connection from=":22_10" to="-91" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":22_5" to="-23" fromLane="0" toLane="2" via=":22_11_0" dir="l" state="m"/>
    <connection from=":22_11" to="-23" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":222_0" to="265" fromLane="0" toLane="1" via=":222_7_0" dir="r" state="m"/>
    <connection from=":222_7" to="265" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":222_1" to="267" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":222_2" to="-223" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":222_2" to="-223" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":222_4" to="265" fromLane="0" toLane="1" via=":222_8_0" dir="l" state="m"/>
    <connection from=":222_8" to="265" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":222_5" to="267" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":222_6" to="-223" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":225_0" to="-226" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":225_0" to="-226" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":225_2" to="276" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":225_3" to="-265" fromLane="0" toLane="1" via=":225_7_0" dir="r" state="m"/>
    <connection from=":225_7" to="-265" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":225_4" to="-226" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":225_5" to="276" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":225_6" to="-265" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":229_0" to="292" fromLane="0" toLane="1" via=":229_21_0" dir="r" state="m"/>
    <connection from=":229_21" to="292" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":229_1" to="284" fromLane="0" toLane="1" via=":229_22_0" dir="R" state="m"/>
    <connection from=":229_22" to="284" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":229_2" to="278" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":229_2" to="278" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":229_4" to="-230" fromLane="0" toLane="1" via=":229_23_0" dir="l" state="m"/>
    <connection from=":229_23" to="-230" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":229_5" to="332" fromLane="0" toLane="1" via=":229_24_0" dir="r" state="m"/>
    <connection from=":229_24" to="332" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":229_6" to="292" fromLane="0" toLane="1" via=":229_25_0" dir="R" state="m"/>
    <connection from=":229_25" to="292" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":229_7" to="284" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":229_8" to="278" fromLane="0" toLane="2" via=":229_26_0" dir="l" state="m"/>
    <connection from=":229_26" to="278" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":229_9" to="-230" fromLane="0" toLane="1" via=":229_27_0" dir="r" state="m"/>
    <connection from=":229_27" to="-230" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":229_10" to="332" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":229_11" to="292" fromLane="0" toLane="1" via=":229_28_0" dir="L" state="m"/>
    <connection from=":229_28" to="292" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":229_12" to="284" fromLane="0" toLane="1" via=":229_29_0" dir="l" state="m"/>
    <connection from=":229_29" to="284" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":229_13" to="278" fromLane="0" toLane="1" via=":229_30_0" dir="r" state="m"/>
    <connection from=":229_30" to="278" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":229_14" to="-230" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":229_15" to="332" fromLane="0" toLane="1" via=":229_31_0" dir="L" state="m"/>
    <connection from=":229_31" to="332" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":229_16" to="292" fromLane="0" toLane="1" via=":229_32_0" dir="l" state="m"/>
    <connection from=":229_32" to="292" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":229_17" to="284" fromLane="0" toLane="1" via=":229_33_0" dir="r" state="m"/>
    <connection from=":229_33" to="284" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":229_18" to="278" fromLane="0" toLane="1" via=":229_34_0" dir="R" state="m"/>
    <connection from=":229_34" to="278" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":229_19" to="-230" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":229_20" to="332" fromLane="0" toLane="1" via=":229_35_0" dir="l" state="m"/>
    <connection from=":229_35" to="332" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":231_0" to="336" fromLane="0" toLane="1" via=":231_6_0" dir="r" state="m"/>
    <connection from=":231_6" to="336" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":231_1" to="334" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":231_2" to="-232" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":231_3" to="336" fromLane="0" toLane="2" via=":231_7_0" dir="l" state="m"/>
    <connection from=":231_7" to="336" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":231_4" to="334" fromLane="0" toLane="1" via=":231_8_0" dir="r" state="m"/>
    <connection from=":231_8" to="334" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":231_5" to="-232" fromLane="0" toLane="1" via=":231_9_0" dir="l" state="m"/>
    <connection from=":231_9" to="-232" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":235_0" to="-236" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":235_1" to="-264" fromLane="0" toLane="2" via=":235_7_0" dir="l" state="m"/>
    <connection from=":235_7" to="-264" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":235_2" to="340" fromLane="0" toLane="1" via=":235_8_0" dir="r" state="m"/>
    <connection from=":235_8" to="340" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":235_3" to="-236" fromLane="0" toLane="1" via=":235_9_0" dir="l" state="m"/>
    <connection from=":235_9" to="-236" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":235_4" to="-264" fromLane="0" toLane="1" via=":235_10_0" dir="r" state="m"/>
    <connection from=":235_10" to="-264" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":235_5" to="340" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":235_5" to="340" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":237_0" to="342" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":237_1" to="-238" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":237_2" to="344" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":237_3" to="342" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":237_4" to="-238" fromLane="0" toLane="1" via=":237_7_0" dir="r" state="m"/>
    <connection from=":237_7" to="-238" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":237_5" to="344" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":237_5" to="344" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":24_0" to="-25" fromLane="0" toLane="1" via=":24_6_0" dir="r" state="m"/>
    <connection from=":24_6" to="-25" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":24_1" to="223" fromLane="0" toLane="1" via=":24_7_0" dir="l" state="m"/>
    <connection from=":24_7" to="223" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":24_2" to="-42" fromLane="0" toLane="1" via=":24_8_0" dir="r" state="m"/>
    <connection from=":24_8" to="-42" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":24_3" to="-25" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":24_4" to="223" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":24_5" to="-42" fromLane="0" toLane="1" via=":24_9_0" dir="l" state="m"/>
    <connection from=":24_9" to="-42" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":245_0" to="346" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":245_1" to="-246" fromLane="0" toLane="1" via=":245_3_0" dir="r" state="m"/>
    <connection from=":245_3" to="-246" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":245_1" to="-246" fromLane="1" toLane="2" via=":245_3_1" dir="r" state="m"/>
    <connection from=":245_3" to="-246" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":247_0" to="377" fromLane="0" toLane="1" via=":247_15_0" dir="r" state="m"/>
    <connection from=":247_15" to="377" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":247_1" to="-248" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247_1" to="-248" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":247_3" to="353" fromLane="0" toLane="1" via=":247_16_0" dir="l" state="m"/>
    <connection from=":247_16" to="353" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":247_4" to="349" fromLane="0" toLane="1" via=":247_17_0" dir="r" state="m"/>
    <connection from=":247_17" to="349" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":247_5" to="377" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247_5" to="377" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":247_7" to="-248" fromLane="0" toLane="2" via=":247_18_0" dir="L" state="m"/>
    <connection from=":247_18" to="-248" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":247_8" to="353" fromLane="0" toLane="1" via=":247_19_0" dir="R" state="m"/>
    <connection from=":247_19" to="353" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":247_9" to="349" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247_9" to="349" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":247_11" to="377" fromLane="0" toLane="2" via=":247_20_0" dir="l" state="m"/>
    <connection from=":247_20" to="377" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":247_12" to="-248" fromLane="0" toLane="1" via=":247_21_0" dir="r" state="m"/>
    <connection from=":247_21" to="-248" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":247_13" to="353" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247_14" to="349" fromLane="0" toLane="2" via=":247_22_0" dir="l" state="m"/>
    <connection from=":247_22" to="349" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":249_0" to="378" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":249_1" to="-250" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":249_2" to="382" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":249_3" to="390" fromLane="0" toLane="1" via=":249_13_0" dir="r" state="m"/>
    <connection from=":249_13" to="390" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":249_4" to="378" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":249_5" to="-250" fromLane="0" toLane="1" via=":249_14_0" dir="l" state="m"/>
    <connection from=":249_14" to="-250" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":249_6" to="382" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":249_7" to="390" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":249_7" to="390" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":249_9" to="378" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":249_10" to="-250" fromLane="0" toLane="1" via=":249_15_0" dir="r" state="m"/>
    <connection from=":249_15" to="-250" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":249_11" to="382" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":249_12" to="390" fromLane="0" toLane="2" via=":249_16_0" dir="l" state="m"/>
    <connection from=":249_16" to="390" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":257_0" to="-258" fromLane="0" toLane="1" via=":257_14_0" dir="r" state="m"/>
    <connection from=":257_14" to="-258" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":257_1" to="-337" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":257_1" to="-337" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":257_3" to="416" fromLane="0" toLane="2" via=":257_15_0" dir="l" state="m"/>
    <connection from=":257_15" to="416" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":257_4" to="392" fromLane="0" toLane="1" via=":257_16_0" dir="r" state="m"/>
    <connection from=":257_16" to="392" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":257_5" to="-258" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":257_6" to="-337" fromLane="0" toLane="2" via=":257_17_0" dir="l" state="m"/>
    <connection from=":257_17" to="-337" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":257_7" to="416" fromLane="0" toLane="1" via=":257_18_0" dir="r" state="m"/>
    <connection from=":257_18" to="416" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":257_8" to="392" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":257_9" to="-258" fromLane="0" toLane="1" via=":257_19_0" dir="l" state="m"/>
    <connection from=":257_19" to="-258" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":257_10" to="-337" fromLane="0" toLane="1" via=":257_20_0" dir="r" state="m"/>
    <connection from=":257_20" to="-337" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":257_11" to="416" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":257_11" to="416" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":257_13" to="392" fromLane="0" toLane="1" via=":257_21_0" dir="l" state="m"/>
    <connection from=":257_21" to="392" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":261_0" to="424" fromLane="0" toLane="1" via=":261_9_0" dir="r" state="m"/>
    <connection from=":261_9" to="424" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":261_1" to="-262" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":261_1" to="-262" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":261_3" to="418" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":261_3" to="418" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":261_5" to="424" fromLane="0" toLane="1" via=":261_10_0" dir="L" state="m"/>
    <connection from=":261_10" to="424" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":261_6" to="-262" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":261_6" to="-262" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":261_8" to="418" fromLane="0" toLane="2" via=":261_11_0" dir="l" state="m"/>
    <connection from=":261_11" to="418" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":266_0" to="431" fromLane="0" toLane="1" via=":266_16_0" dir="r" state="m"/>
    <connection from=":266_16" to="431" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":266_1" to="429" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266_1" to="429" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":266_3" to="447" fromLane="0" toLane="2" via=":266_17_0" dir="L" state="m"/>
    <connection from=":266_17" to="447" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":266_4" to="-267" fromLane="0" toLane="1" via=":266_18_0" dir="R" state="m"/>
    <connection from=":266_18" to="-267" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":266_5" to="431" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266_5" to="431" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":266_7" to="429" fromLane="0" toLane="2" via=":266_19_0" dir="l" state="m"/>
    <connection from=":266_19" to="429" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":266_8" to="447" fromLane="0" toLane="1" via=":266_20_0" dir="r" state="m"/>
    <connection from=":266_20" to="447" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":266_9" to="-267" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266_9" to="-267" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":266_11" to="431" fromLane="0" toLane="2" via=":266_21_0" dir="l" state="m"/>
    <connection from=":266_21" to="431" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":266_12" to="429" fromLane="0" toLane="1" via=":266_22_0" dir="r" state="m"/>
    <connection from=":266_22" to="429" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":266_13" to="447" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266_13" to="447" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":266_15" to="-267" fromLane="0" toLane="2" via=":266_23_0" dir="l" state="m"/>
    <connection from=":266_23" to="-267" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":277_0" to="450" fromLane="0" toLane="1" via=":277_8_0" dir="r" state="m"/>
    <connection from=":277_8" to="450" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":277_1" to="452" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":277_1" to="452" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":277_3" to="-278" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":277_4" to="450" fromLane="0" toLane="1" via=":277_9_0" dir="l" state="m"/>
    <connection from=":277_9" to="450" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":277_5" to="452" fromLane="0" toLane="1" via=":277_10_0" dir="r" state="m"/>
    <connection from=":277_10" to="452" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":277_5" to="452" fromLane="1" toLane="2" via=":277_10_1" dir="r" state="m"/>
    <connection from=":277_10" to="452" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":277_7" to="-278" fromLane="0" toLane="1" via=":277_11_0" dir="l" state="m"/>
    <connection from=":277_11" to="-278" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":283_0" to="-450" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":283_0" to="-450" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":283_2" to="-284" fromLane="0" toLane="1" via=":283_3_0" dir="r" state="m"/>
    <connection from=":283_3" to="-284" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":291_0" to="-346" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":291_0" to="-346" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":291_2" to="-292" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":389_0" to="-425" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":389_0" to="-425" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":389_2" to="-390" fromLane="0" toLane="1" via=":389_3_0" dir="r" state="m"/>
    <connection from=":389_3" to="-390" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":40_0" to="69" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":40_1" to="65" fromLane="0" toLane="2" via=":40_13_0" dir="L" state="m"/>
    <connection from=":40_13" to="65" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":40_2" to="-41" fromLane="0" toLane="1" via=":40_14_0" dir="l" state="m"/>
    <connection from=":40_14" to="-41" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":40_3" to="64" fromLane="0" toLane="1" via=":40_15_0" dir="r" state="m"/>
    <connection from=":40_15" to="64" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":40_4" to="69" fromLane="0" toLane="1" via=":40_16_0" dir="L" state="m"/>
    <connection from=":40_16" to="69" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":40_5" to="65" fromLane="0" toLane="2" via=":40_17_0" dir="l" state="m"/>
    <connection from=":40_17" to="65" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":40_6" to="-41" fromLane="0" toLane="1" via=":40_18_0" dir="r" state="m"/>
    <connection from=":40_18" to="-41" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":40_7" to="64" fromLane="0" toLane="2" via=":40_19_0" dir="R" state="m"/>
    <connection from=":40_19" to="64" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":40_8" to="69" fromLane="0" toLane="1" via=":40_20_0" dir="l" state="m"/>
    <connection from=":40_20" to="69" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":40_9" to="65" fromLane="0" toLane="1" via=":40_21_0" dir="r" state="m"/>
    <connection from=":40_21" to="65" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":40_10" to="-41" fromLane="0" toLane="1" via=":40_22_0" dir="R" state="m"/>
    <connection from=":40_22" to="-41" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":40_11" to="64" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":40_11" to="64" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":43_0" to="-44" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":43_0" to="-44" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":43_2" to="337" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":45_0" to="234" fromLane="0" toLane="1" via=":45_13_0" dir="r" state="m"/>
    <connection from=":45_13" to="234" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":45_1" to="-74" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_2" to="-46" fromLane="0" toLane="2" via=":45_14_0" dir="l" state="m"/>
    <connection from=":45_14" to="-46" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":45_3" to="236" fromLane="0" toLane="1" via=":45_15_0" dir="r" state="m"/>
    <connection from=":45_15" to="236" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":45_4" to="234" fromLane="0" toLane="1" via=":45_16_0" dir="L" state="m"/>
    <connection from=":45_16" to="234" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":45_5" to="-74" fromLane="0" toLane="1" via=":45_17_0" dir="l" state="m"/>
    <connection from=":45_17" to="-74" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":45_6" to="-46" fromLane="0" toLane="1" via=":45_18_0" dir="r" state="m"/>
    <connection from=":45_18" to="-46" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":45_7" to="236" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_7" to="236" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":45_9" to="234" fromLane="0" toLane="1" via=":45_19_0" dir="l" state="m"/>
    <connection from=":45_19" to="234" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":45_10" to="-74" fromLane="0" toLane="1" via=":45_20_0" dir="r" state="m"/>
    <connection from=":45_20" to="-74" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":45_11" to="-46" fromLane="0" toLane="2" via=":45_21_0" dir="R" state="m"/>
    <connection from=":45_21" to="-46" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":45_12" to="236" fromLane="0" toLane="2" via=":45_22_0" dir="l" state="m"/>
    <connection from=":45_22" to="236" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":47_0" to="-48" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":47_1" to="-57" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":47_2" to="96" fromLane="0" toLane="1" via=":47_7_0" dir="r" state="m"/>
    <connection from=":47_7" to="96" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":47_2" to="96" fromLane="1" toLane="2" via=":47_7_1" dir="r" state="m"/>
    <connection from=":47_7" to="96" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":47_4" to="-48" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":47_5" to="-57" fromLane="0" toLane="1" via=":47_8_0" dir="R" state="m"/>
    <connection from=":47_8" to="-57" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":47_6" to="96" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":51_0" to="97" fromLane="0" toLane="1" via=":51_7_0" dir="r" state="m"/>
    <connection from=":51_7" to="97" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":51_1" to="-64" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":51_2" to="-52" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":51_2" to="-52" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":51_4" to="97" fromLane="0" toLane="1" via=":51_8_0" dir="l" state="m"/>
    <connection from=":51_8" to="97" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":51_5" to="-64" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":51_6" to="-52" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":55_0" to="82" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":55_1" to="78" fromLane="0" toLane="2" via=":55_13_0" dir="L" state="m"/>
    <connection from=":55_13" to="78" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":55_2" to="-56" fromLane="0" toLane="1" via=":55_14_0" dir="l" state="m"/>
    <connection from=":55_14" to="-56" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":55_3" to="74" fromLane="0" toLane="1" via=":55_15_0" dir="r" state="m"/>
    <connection from=":55_15" to="74" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":55_4" to="82" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":55_5" to="78" fromLane="0" toLane="2" via=":55_16_0" dir="l" state="m"/>
    <connection from=":55_16" to="78" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":55_6" to="-56" fromLane="0" toLane="1" via=":55_17_0" dir="r" state="m"/>
    <connection from=":55_17" to="-56" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":55_7" to="74" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":55_8" to="82" fromLane="0" toLane="2" via=":55_18_0" dir="l" state="m"/>
    <connection from=":55_18" to="82" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":55_9" to="78" fromLane="0" toLane="1" via=":55_19_0" dir="r" state="m"/>
    <connection from=":55_19" to="78" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":55_10" to="-56" fromLane="0" toLane="1" via=":55_20_0" dir="R" state="m"/>
    <connection from=":55_20" to="-56" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":55_11" to="74" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":55_11" to="74" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":6_0" to="-7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_0" to="-7" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":6_2" to="42" fromLane="0" toLane="1" via=":6_8_0" dir="l" state="m"/>
    <connection from=":6_8" to="42" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":6_3" to="44" fromLane="0" toLane="1" via=":6_9_0" dir="r" state="m"/>
    <connection from=":6_9" to="44" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":6_4" to="-7" fromLane="0" toLane="2" via=":6_10_0" dir="l" state="m"/>
    <connection from=":6_10" to="-7" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":6_5" to="42" fromLane="0" toLane="1" via=":6_11_0" dir="r" state="m"/>
    <connection from=":6_11" to="42" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":6_6" to="44" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_6" to="44" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":60_0" to="88" fromLane="0" toLane="1" via=":60_12_0" dir="r" state="m"/>
    <connection from=":60_12" to="88" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":60_1" to="-61" fromLane="0" toLane="1" via=":60_13_0" dir="R" state="m"/>
    <connection from=":60_13" to="-61" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":60_2" to="84" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":60_3" to="86" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":60_4" to="88" fromLane="0" toLane="1" via=":60_14_0" dir="L" state="m"/>
    <connection from=":60_14" to="88" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":60_5" to="-61" fromLane="0" toLane="1" via=":60_15_0" dir="l" state="m"/>
    <connection from=":60_15" to="-61" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":60_6" to="84" fromLane="0" toLane="1" via=":60_16_0" dir="r" state="m"/>
    <connection from=":60_16" to="84" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":60_7" to="86" fromLane="0" toLane="1" via=":60_17_0" dir="L" state="m"/>
    <connection from=":60_17" to="86" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":60_8" to="88" fromLane="0" toLane="1" via=":60_18_0" dir="l" state="m"/>
    <connection from=":60_18" to="88" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":60_9" to="-61" fromLane="0" toLane="1" via=":60_19_0" dir="r" state="m"/>
    <connection from=":60_19" to="-61" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":60_10" to="84" fromLane="0" toLane="1" via=":60_20_0" dir="R" state="m"/>
    <connection from=":60_20" to="84" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":60_11" to="86" fromLane="0" toLane="1" via=":60_21_0" dir="l" state="m"/>
    <connection from=":60_21" to="86" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":68_0" to="93" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":68_0" to="93" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":68_2" to="91" fromLane="0" toLane="1" via=":68_7_0" dir="l" state="m"/>
    <connection from=":68_7" to="91" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":68_3" to="-69" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":68_4" to="93" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":68_5" to="91" fromLane="0" toLane="1" via=":68_8_0" dir="r" state="m"/>
    <connection from=":68_8" to="91" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":68_6" to="-69" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":77_0" to="98" fromLane="0" toLane="1" via=":77_8_0" dir="r" state="m"/>
    <connection from=":77_8" to="98" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":77_0" to="98" fromLane="1" toLane="2" via=":77_8_1" dir="r" state="m"/>
    <connection from=":77_8" to="98" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":77_2" to="-97" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":77_3" to="-78" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":77_4" to="98" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":77_4" to="98" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":77_6" to="-97" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":77_7" to="-78" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":81_0" to="102" fromLane="0" toLane="1" via=":81_13_0" dir="r" state="m"/>
    <connection from=":81_13" to="102" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":81_1" to="-98" fromLane="0" toLane="1" via=":81_14_0" dir="L" state="m"/>
    <connection from=":81_14" to="-98" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":81_2" to="-82" fromLane="0" toLane="2" via=":81_15_0" dir="l" state="m"/>
    <connection from=":81_15" to="-82" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":81_3" to="110" fromLane="0" toLane="1" via=":81_16_0" dir="r" state="m"/>
    <connection from=":81_16" to="110" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":81_4" to="102" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":81_5" to="-98" fromLane="0" toLane="1" via=":81_17_0" dir="l" state="m"/>
    <connection from=":81_17" to="-98" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":81_6" to="-82" fromLane="0" toLane="1" via=":81_18_0" dir="r" state="m"/>
    <connection from=":81_18" to="-82" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":81_7" to="110" fromLane="0" toLane="2" via=":81_19_0" dir="R" state="m"/>
    <connection from=":81_19" to="110" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":81_8" to="102" fromLane="0" toLane="1" via=":81_20_0" dir="l" state="m"/>
    <connection from=":81_20" to="102" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":81_9" to="-98" fromLane="0" toLane="1" via=":81_21_0" dir="r" state="m"/>
    <connection from=":81_21" to="-98" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":81_10" to="-82" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":81_10" to="-82" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":81_12" to="110" fromLane="0" toLane="2" via=":81_22_0" dir="l" state="m"/>
    <connection from=":81_22" to="110" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":83_0" to="116" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":83_1" to="-84" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":83_1" to="-84" fromLane="1" toLane="2" via=":83_3_0" dir="r" state="m"/>
    <connection from=":83_3" to="-84" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":85_0" to="-86" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":85_0" to="-86" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":85_2" to="-378" fromLane="0" toLane="1" via=":85_14_0" dir="L" state="m"/>
    <connection from=":85_14" to="-378" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":85_3" to="425" fromLane="0" toLane="2" via=":85_15_0" dir="l" state="m"/>
    <connection from=":85_15" to="425" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":85_4" to="262" fromLane="0" toLane="1" via=":85_16_0" dir="r" state="m"/>
    <connection from=":85_16" to="262" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":85_5" to="-86" fromLane="0" toLane="1" via=":85_17_0" dir="L" state="m"/>
    <connection from=":85_17" to="-86" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":85_5" to="-86" fromLane="1" toLane="2" via=":85_17_1" dir="L" state="m"/>
    <connection from=":85_17" to="-86" fromLane="1" toLane="2" dir="L" state="m"/>
    <connection from=":85_7" to="-378" fromLane="0" toLane="1" via=":85_18_0" dir="l" state="m"/>
    <connection from=":85_18" to="-378" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":85_8" to="425" fromLane="0" toLane="1" via=":85_19_0" dir="r" state="m"/>
    <connection from=":85_19" to="425" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":85_9" to="262" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":85_10" to="-86" fromLane="0" toLane="2" via=":85_20_0" dir="l" state="m"/>
    <connection from=":85_20" to="-86" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":85_11" to="-378" fromLane="0" toLane="1" via=":85_21_0" dir="r" state="m"/>
    <connection from=":85_21" to="-378" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":85_12" to="425" fromLane="0" toLane="2" via=":85_22_0" dir="R" state="m"/>
    <connection from=":85_22" to="425" fromLane="0" toLane="2" dir="R" state="m"/>
    <connection from=":85_13" to="262" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":87_0" to="264" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":87_1" to="-96" fromLane="0" toLane="1" via=":87_6_0" dir="l" state="m"/>
    <connection from=":87_6" to="-96" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":87_2" to="-88" fromLane="0" toLane="1" via=":87_7_0" dir="r" state="m"/>
    <connection from=":87_7" to="-88" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":87_3" to="264" fromLane="0" toLane="1" via=":87_8_0" dir="l" state="m"/>
    <connection from=":87_8" to="264" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":87_4" to="-96" fromLane="0" toLane="1" via=":87_9_0" dir="r" state="m"/>
    <connection from=":87_9" to="-96" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":87_5" to="-88" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":92_0" to="230" fromLane="0" toLane="1" via=":92_13_0" dir="r" state="m"/>
    <connection from=":92_13" to="230" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":92_1" to="232" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":92_1" to="232" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":92_3" to="226" fromLane="0" toLane="1" via=":92_14_0" dir="l" state="m"/>
    <connection from=":92_14" to="226" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":92_4" to="-93" fromLane="0" toLane="1" via=":92_15_0" dir="r" state="m"/>
    <connection from=":92_15" to="-93" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":92_5" to="230" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":92_6" to="232" fromLane="0" toLane="2" via=":92_16_0" dir="l" state="m"/>
    <connection from=":92_16" to="232" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":92_7" to="226" fromLane="0" toLane="1" via=":92_17_0" dir="r" state="m"/>
    <connection from=":92_17" to="226" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":92_8" to="-93" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":92_9" to="230" fromLane="0" toLane="1" via=":92_18_0" dir="L" state="m"/>
    <connection from=":92_18" to="230" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":92_10" to="232" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":92_11" to="226" fromLane="0" toLane="1" via=":92_19_0" dir="L" state="m"/>
    <connection from=":92_19" to="226" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":92_12" to="-93" fromLane="0" toLane="1" via=":92_20_0" dir="l" state="m"/>
    <connection from=":92_20" to="-93" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c3" fromLane="0" toLane="0" tl="1" linkIndex="18" dir="s" state="M"/>
    <connection from=":1_w0" to="11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-21" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" tl="1" linkIndex="15" dir="s" state="M"/>
    <connection from=":1_w1" to="21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" tl="1" linkIndex="16" dir="s" state="M"/>
    <connection from=":1_w2" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-3" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w3" to=":1_c2" fromLane="0" toLane="0" tl="1" linkIndex="17" dir="s" state="M"/>
    <connection from=":1_w3" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-11" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c0" to=":10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c1" to=":10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c2" to=":10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c3" to=":10_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c4" to=":10_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w0" to=":10_c4" fromLane="0" toLane="0" tl="10" linkIndex="25" dir="s" state="M"/>
    <connection from=":10_w0" to="56" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-46" to=":10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w1" to=":10_c0" fromLane="0" toLane="0" tl="10" linkIndex="21" dir="s" state="M"/>
    <connection from=":10_w1" to="46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-48" to=":10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w2" to=":10_c1" fromLane="0" toLane="0" tl="10" linkIndex="22" dir="s" state="M"/>
    <connection from=":10_w2" to="48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="11" to=":10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w3" to=":10_c2" fromLane="0" toLane="0" tl="10" linkIndex="23" dir="s" state="M"/>
    <connection from=":10_w3" to="-11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52" to=":10_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w4" to=":10_c3" fromLane="0" toLane="0" tl="10" linkIndex="24" dir="s" state="M"/>
    <connection from=":10_w4" to="52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-56" to=":10_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":101_c0" to=":101_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":101_c1" to=":101_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":101_c2" to=":101_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":101_c3" to=":101_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":101_w0" to=":101_c3" fromLane="0" toLane="0" tl="101" linkIndex="16" dir="s" state="M"/>
    <connection from=":101_w0" to="246" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-238" to=":101_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":101_w1" to=":101_c0" fromLane="0" toLane="0" tl="101" linkIndex="13" dir="s" state="M"/>
    <connection from=":101_w1" to="238" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="102" to=":101_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":101_w2" to=":101_c1" fromLane="0" toLane="0" tl="101" linkIndex="14" dir="s" state="M"/>
    <connection from=":101_w2" to="-102" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-240" to=":101_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":101_w3" to=":101_c2" fromLane="0" toLane="0" tl="101" linkIndex="15" dir="s" state="M"/>
    <connection from=":101_w3" to="240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-246" to=":101_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":109_c0" to=":109_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":109_c1" to=":109_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":109_c2" to=":109_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":109_w0" to=":109_c2" fromLane="0" toLane="0" tl="109" linkIndex="8" dir="s" state="M"/>
    <connection from=":109_w0" to="-110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-248" to=":109_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":109_w1" to=":109_c0" fromLane="0" toLane="0" tl="109" linkIndex="6" dir="s" state="M"/>
    <connection from=":109_w1" to="248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="234" to=":109_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":109_w2" to=":109_c1" fromLane="0" toLane="0" tl="109" linkIndex="7" dir="s" state="M"/>
    <connection from=":109_w2" to="-234" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="110" to=":109_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":115_c0" to=":115_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":115_c1" to=":115_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":115_c2" to=":115_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":115_w0" to=":115_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":115_w0" to="-116" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-250" to=":115_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":115_w1" to=":115_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":115_w1" to="250" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-258" to=":115_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":115_w2" to=":115_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":115_w2" to="258" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="116" to=":115_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c1" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c2" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c3" to=":2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to=":2_c3" fromLane="0" toLane="0" tl="2" linkIndex="18" dir="s" state="M"/>
    <connection from=":2_w0" to="41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to=":2_c0" fromLane="0" toLane="0" tl="2" linkIndex="15" dir="s" state="M"/>
    <connection from=":2_w1" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w2" to=":2_c1" fromLane="0" toLane="0" tl="2" linkIndex="16" dir="s" state="M"/>
    <connection from=":2_w2" to="25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-23" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w3" to=":2_c2" fromLane="0" toLane="0" tl="2" linkIndex="17" dir="s" state="M"/>
    <connection from=":2_w3" to="23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-41" to=":2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_c0" to=":20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_c1" to=":20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_c2" to=":20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_w0" to=":20_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":20_w0" to="57" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-61" to=":20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_w1" to=":20_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":20_w1" to="61" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="21" to=":20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_w2" to=":20_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":20_w2" to="-21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-57" to=":20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_c0" to=":22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_c1" to=":22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_c2" to=":22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_w0" to=":22_c2" fromLane="0" toLane="0" tl="22" linkIndex="8" dir="s" state="M"/>
    <connection from=":22_w0" to="-65" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23" to=":22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_w1" to=":22_c0" fromLane="0" toLane="0" tl="22" linkIndex="6" dir="s" state="M"/>
    <connection from=":22_w1" to="-23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="91" to=":22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_w2" to=":22_c1" fromLane="0" toLane="0" tl="22" linkIndex="7" dir="s" state="M"/>
    <connection from=":22_w2" to="-91" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="65" to=":22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_c0" to=":222_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_c1" to=":222_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_c2" to=":222_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_w0" to=":222_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":222_w0" to="265" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="223" to=":222_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_w1" to=":222_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":222_w1" to="-223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-267" to=":222_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_w2" to=":222_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":222_w2" to="267" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-265" to=":222_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_c0" to=":225_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_c1" to=":225_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_c2" to=":225_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_w0" to=":225_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":225_w0" to="-226" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="265" to=":225_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_w1" to=":225_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":225_w1" to="-265" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-276" to=":225_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_w2" to=":225_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":225_w2" to="276" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="226" to=":225_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_c0" to=":229_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_c1" to=":229_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_c2" to=":229_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_c3" to=":229_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_c4" to=":229_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_w0" to=":229_c4" fromLane="0" toLane="0" tl="229" linkIndex="25" dir="s" state="M"/>
    <connection from=":229_w0" to="292" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-332" to=":229_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_w1" to=":229_c0" fromLane="0" toLane="0" tl="229" linkIndex="21" dir="s" state="M"/>
    <connection from=":229_w1" to="332" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="230" to=":229_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_w2" to=":229_c1" fromLane="0" toLane="0" tl="229" linkIndex="22" dir="s" state="M"/>
    <connection from=":229_w2" to="-230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-278" to=":229_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_w3" to=":229_c2" fromLane="0" toLane="0" tl="229" linkIndex="23" dir="s" state="M"/>
    <connection from=":229_w3" to="278" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-284" to=":229_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":229_w4" to=":229_c3" fromLane="0" toLane="0" tl="229" linkIndex="24" dir="s" state="M"/>
    <connection from=":229_w4" to="284" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-292" to=":229_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_c0" to=":231_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_c1" to=":231_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_c2" to=":231_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_w0" to=":231_c2" fromLane="0" toLane="0" tl="231" linkIndex="8" dir="s" state="M"/>
    <connection from=":231_w0" to="336" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="232" to=":231_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_w1" to=":231_c0" fromLane="0" toLane="0" tl="231" linkIndex="6" dir="s" state="M"/>
    <connection from=":231_w1" to="-232" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-334" to=":231_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_w2" to=":231_c1" fromLane="0" toLane="0" tl="231" linkIndex="7" dir="s" state="M"/>
    <connection from=":231_w2" to="334" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-336" to=":231_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":235_c0" to=":235_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":235_c1" to=":235_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":235_c2" to=":235_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":235_w0" to=":235_c2" fromLane="0" toLane="0" tl="235" linkIndex="9" dir="s" state="M"/>
    <connection from=":235_w0" to="-236" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-340" to=":235_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":235_w1" to=":235_c0" fromLane="0" toLane="0" tl="235" linkIndex="7" dir="s" state="M"/>
    <connection from=":235_w1" to="340" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="264" to=":235_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":235_w2" to=":235_c1" fromLane="0" toLane="0" tl="235" linkIndex="8" dir="s" state="M"/>
    <connection from=":235_w2" to="-264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="236" to=":235_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_c0" to=":237_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_c1" to=":237_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_c2" to=":237_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_w0" to=":237_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":237_w0" to="342" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-344" to=":237_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_w1" to=":237_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":237_w1" to="344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="238" to=":237_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_w2" to=":237_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":237_w2" to="-238" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-342" to=":237_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":239_w0" to="-240" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="240" to=":239_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_c0" to=":24_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_c1" to=":24_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_c2" to=":24_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_w0" to=":24_c2" fromLane="0" toLane="0" tl="24" linkIndex="8" dir="s" state="M"/>
    <connection from=":24_w0" to="-25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="42" to=":24_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_w1" to=":24_c0" fromLane="0" toLane="0" tl="24" linkIndex="6" dir="s" state="M"/>
    <connection from=":24_w1" to="-42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-223" to=":24_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_w2" to=":24_c1" fromLane="0" toLane="0" tl="24" linkIndex="7" dir="s" state="M"/>
    <connection from=":24_w2" to="223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25" to=":24_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":245_c0" to=":245_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":245_w0" to="346" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="246" to=":245_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":245_w1" to=":245_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":245_w1" to="-246" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-346" to=":245_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_c0" to=":247_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_c1" to=":247_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_c2" to=":247_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_c3" to=":247_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_w0" to=":247_c3" fromLane="0" toLane="0" tl="247" linkIndex="18" dir="s" state="M"/>
    <connection from=":247_w0" to="377" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-349" to=":247_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_w1" to=":247_c0" fromLane="0" toLane="0" tl="247" linkIndex="15" dir="s" state="M"/>
    <connection from=":247_w1" to="349" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-353" to=":247_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_w2" to=":247_c1" fromLane="0" toLane="0" tl="247" linkIndex="16" dir="s" state="M"/>
    <connection from=":247_w2" to="353" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="248" to=":247_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247_w3" to=":247_c2" fromLane="0" toLane="0" tl="247" linkIndex="17" dir="s" state="M"/>
    <connection from=":247_w3" to="-248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-377" to=":247_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_c0" to=":249_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_c1" to=":249_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_c2" to=":249_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_c3" to=":249_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_w0" to=":249_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":249_w0" to="378" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-390" to=":249_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_w1" to=":249_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":249_w1" to="390" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-382" to=":249_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_w2" to=":249_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":249_w2" to="382" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="250" to=":249_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":249_w3" to=":249_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":249_w3" to="-250" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-378" to=":249_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":257_c0" to=":257_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":257_c1" to=":257_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":257_c2" to=":257_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":257_c3" to=":257_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":257_w0" to=":257_c3" fromLane="0" toLane="0" tl="257" linkIndex="17" dir="s" state="M"/>
    <connection from=":257_w0" to="-258" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-392" to=":257_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":257_w1" to=":257_c0" fromLane="0" toLane="0" tl="257" linkIndex="14" dir="s" state="M"/>
    <connection from=":257_w1" to="392" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-416" to=":257_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":257_w2" to=":257_c1" fromLane="0" toLane="0" tl="257" linkIndex="15" dir="s" state="M"/>
    <connection from=":257_w2" to="416" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="337" to=":257_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":257_w3" to=":257_c2" fromLane="0" toLane="0" tl="257" linkIndex="16" dir="s" state="M"/>
    <connection from=":257_w3" to="-337" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="258" to=":257_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":261_c0" to=":261_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":261_c1" to=":261_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":261_c2" to=":261_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":261_w0" to=":261_c2" fromLane="0" toLane="0" tl="261" linkIndex="11" dir="s" state="M"/>
    <connection from=":261_w0" to="424" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-418" to=":261_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":261_w1" to=":261_c0" fromLane="0" toLane="0" tl="261" linkIndex="9" dir="s" state="M"/>
    <connection from=":261_w1" to="418" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="262" to=":261_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":261_w2" to=":261_c1" fromLane="0" toLane="0" tl="261" linkIndex="10" dir="s" state="M"/>
    <connection from=":261_w2" to="-262" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-424" to=":261_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_c0" to=":266_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_c1" to=":266_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_c2" to=":266_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_c3" to=":266_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_w0" to=":266_c3" fromLane="0" toLane="0" tl="266" linkIndex="19" dir="s" state="M"/>
    <connection from=":266_w0" to="431" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="267" to=":266_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_w1" to=":266_c0" fromLane="0" toLane="0" tl="266" linkIndex="16" dir="s" state="M"/>
    <connection from=":266_w1" to="-267" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-447" to=":266_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_w2" to=":266_c1" fromLane="0" toLane="0" tl="266" linkIndex="17" dir="s" state="M"/>
    <connection from=":266_w2" to="447" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-429" to=":266_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266_w3" to=":266_c2" fromLane="0" toLane="0" tl="266" linkIndex="18" dir="s" state="M"/>
    <connection from=":266_w3" to="429" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-431" to=":266_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":275_w0" to="-276" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="276" to=":275_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277_c0" to=":277_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277_c1" to=":277_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277_c2" to=":277_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277_w0" to=":277_c2" fromLane="0" toLane="0" tl="277" linkIndex="10" dir="s" state="M"/>
    <connection from=":277_w0" to="450" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="278" to=":277_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277_w1" to=":277_c0" fromLane="0" toLane="0" tl="277" linkIndex="8" dir="s" state="M"/>
    <connection from=":277_w1" to="-278" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-452" to=":277_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277_w2" to=":277_c1" fromLane="0" toLane="0" tl="277" linkIndex="9" dir="s" state="M"/>
    <connection from=":277_w2" to="452" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-450" to=":277_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283_c0" to=":283_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283_w0" to="-450" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="284" to=":283_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283_w1" to=":283_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":283_w1" to="-284" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="450" to=":283_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291_c0" to=":291_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291_w0" to="-346" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="292" to=":291_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291_w1" to=":291_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":291_w1" to="-292" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="346" to=":291_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":331_w0" to="-332" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="332" to=":331_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":333_w0" to="-334" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="334" to=":333_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335_w0" to="-336" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="336" to=":335_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":339_w0" to="-340" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="340" to=":339_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":341_w0" to="-342" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="342" to=":341_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":343_w0" to="-344" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="344" to=":343_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":348_w0" to="-349" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="349" to=":348_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":352_w0" to="-353" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="353" to=":352_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":376_w0" to="-377" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="377" to=":376_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":381_w0" to="-382" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="382" to=":381_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":389_c0" to=":389_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":389_w0" to="-425" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="390" to=":389_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":389_w1" to=":389_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":389_w1" to="-390" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="425" to=":389_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":391_w0" to="-392" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="392" to=":391_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_c0" to=":40_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_c1" to=":40_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_c2" to=":40_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_c3" to=":40_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_w0" to=":40_c3" fromLane="0" toLane="0" tl="40" linkIndex="16" dir="s" state="M"/>
    <connection from=":40_w0" to="69" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-64" to=":40_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_w1" to=":40_c0" fromLane="0" toLane="0" tl="40" linkIndex="13" dir="s" state="M"/>
    <connection from=":40_w1" to="64" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="41" to=":40_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_w2" to=":40_c1" fromLane="0" toLane="0" tl="40" linkIndex="14" dir="s" state="M"/>
    <connection from=":40_w2" to="-41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-65" to=":40_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_w3" to=":40_c2" fromLane="0" toLane="0" tl="40" linkIndex="15" dir="s" state="M"/>
    <connection from=":40_w3" to="65" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-69" to=":40_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":415_w0" to="-416" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="416" to=":415_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":417_w0" to="-418" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="418" to=":417_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":423_w0" to="-424" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="424" to=":423_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":428_w0" to="-429" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="429" to=":428_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43_c0" to=":43_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43_w0" to="-44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-337" to=":43_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43_w1" to=":43_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":43_w1" to="337" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="44" to=":43_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":430_w0" to="-431" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="431" to=":430_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":446_w0" to="-447" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="447" to=":446_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c0" to=":45_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c1" to=":45_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c2" to=":45_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_c3" to=":45_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w0" to=":45_c3" fromLane="0" toLane="0" tl="45" linkIndex="16" dir="s" state="M"/>
    <connection from=":45_w0" to="234" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-236" to=":45_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w1" to=":45_c0" fromLane="0" toLane="0" tl="45" linkIndex="13" dir="s" state="M"/>
    <connection from=":45_w1" to="236" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="46" to=":45_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w2" to=":45_c1" fromLane="0" toLane="0" tl="45" linkIndex="14" dir="s" state="M"/>
    <connection from=":45_w2" to="-46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="74" to=":45_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_w3" to=":45_c2" fromLane="0" toLane="0" tl="45" linkIndex="15" dir="s" state="M"/>
    <connection from=":45_w3" to="-74" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-234" to=":45_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":451_w0" to="-452" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="452" to=":451_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_c0" to=":47_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_c1" to=":47_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_c2" to=":47_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_w0" to=":47_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":47_w0" to="-48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-96" to=":47_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_w1" to=":47_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":47_w1" to="96" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="57" to=":47_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_w2" to=":47_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":47_w2" to="-57" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="48" to=":47_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_c0" to=":51_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_c1" to=":51_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_c2" to=":51_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_w0" to=":51_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":51_w0" to="97" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52" to=":51_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_w1" to=":51_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":51_w1" to="-52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="64" to=":51_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_w2" to=":51_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":51_w2" to="-64" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-97" to=":51_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55_c0" to=":55_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55_c1" to=":55_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55_c2" to=":55_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55_c3" to=":55_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55_w0" to=":55_c3" fromLane="0" toLane="0" tl="55" linkIndex="16" dir="s" state="M"/>
    <connection from=":55_w0" to="82" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-74" to=":55_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55_w1" to=":55_c0" fromLane="0" toLane="0" tl="55" linkIndex="13" dir="s" state="M"/>
    <connection from=":55_w1" to="74" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="56" to=":55_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55_w2" to=":55_c1" fromLane="0" toLane="0" tl="55" linkIndex="14" dir="s" state="M"/>
    <connection from=":55_w2" to="-56" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-78" to=":55_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55_w3" to=":55_c2" fromLane="0" toLane="0" tl="55" linkIndex="15" dir="s" state="M"/>
    <connection from=":55_w3" to="78" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-82" to=":55_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c0" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c1" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c2" to=":6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w0" to=":6_c2" fromLane="0" toLane="0" tl="6" linkIndex="10" dir="s" state="M"/>
    <connection from=":6_w0" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-44" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w1" to=":6_c0" fromLane="0" toLane="0" tl="6" linkIndex="8" dir="s" state="M"/>
    <connection from=":6_w1" to="44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-42" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w2" to=":6_c1" fromLane="0" toLane="0" tl="6" linkIndex="9" dir="s" state="M"/>
    <connection from=":6_w2" to="42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7" to=":6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":60_c0" to=":60_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":60_c1" to=":60_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":60_c2" to=":60_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":60_c3" to=":60_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":60_w0" to=":60_c3" fromLane="0" toLane="0" tl="60" linkIndex="15" dir="s" state="M"/>
    <connection from=":60_w0" to="88" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-86" to=":60_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":60_w1" to=":60_c0" fromLane="0" toLane="0" tl="60" linkIndex="12" dir="s" state="M"/>
    <connection from=":60_w1" to="86" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-84" to=":60_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":60_w2" to=":60_c1" fromLane="0" toLane="0" tl="60" linkIndex="13" dir="s" state="M"/>
    <connection from=":60_w2" to="84" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="61" to=":60_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":60_w3" to=":60_c2" fromLane="0" toLane="0" tl="60" linkIndex="14" dir="s" state="M"/>
    <connection from=":60_w3" to="-61" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-88" to=":60_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":68_c0" to=":68_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":68_c1" to=":68_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":68_c2" to=":68_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":68_w0" to=":68_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":68_w0" to="93" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="69" to=":68_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":68_w1" to=":68_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":68_w1" to="-69" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-91" to=":68_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":68_w2" to=":68_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":68_w2" to="91" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-93" to=":68_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":77_c0" to=":77_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":77_c1" to=":77_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":77_c2" to=":77_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":77_w0" to=":77_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":77_w0" to="98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="78" to=":77_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":77_w1" to=":77_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":77_w1" to="-78" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="97" to=":77_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":77_w2" to=":77_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":77_w2" to="-97" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-98" to=":77_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_c0" to=":81_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_c1" to=":81_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_c2" to=":81_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_c3" to=":81_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_w0" to=":81_c3" fromLane="0" toLane="0" tl="81" linkIndex="16" dir="s" state="M"/>
    <connection from=":81_w0" to="102" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-110" to=":81_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_w1" to=":81_c0" fromLane="0" toLane="0" tl="81" linkIndex="13" dir="s" state="M"/>
    <connection from=":81_w1" to="110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="82" to=":81_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_w2" to=":81_c1" fromLane="0" toLane="0" tl="81" linkIndex="14" dir="s" state="M"/>
    <connection from=":81_w2" to="-82" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="98" to=":81_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_w3" to=":81_c2" fromLane="0" toLane="0" tl="81" linkIndex="15" dir="s" state="M"/>
    <connection from=":81_w3" to="-98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-102" to=":81_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":83_c0" to=":83_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":83_w0" to="116" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="84" to=":83_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":83_w1" to=":83_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":83_w1" to="-84" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-116" to=":83_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":85_c0" to=":85_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":85_c1" to=":85_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":85_c2" to=":85_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":85_c3" to=":85_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":85_w0" to=":85_c3" fromLane="0" toLane="0" tl="85" linkIndex="17" dir="s" state="M"/>
    <connection from=":85_w0" to="-86" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-262" to=":85_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":85_w1" to=":85_c0" fromLane="0" toLane="0" tl="85" linkIndex="14" dir="s" state="M"/>
    <connection from=":85_w1" to="262" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-425" to=":85_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":85_w2" to=":85_c1" fromLane="0" toLane="0" tl="85" linkIndex="15" dir="s" state="M"/>
    <connection from=":85_w2" to="425" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="378" to=":85_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":85_w3" to=":85_c2" fromLane="0" toLane="0" tl="85" linkIndex="16" dir="s" state="M"/>
    <connection from=":85_w3" to="-378" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="86" to=":85_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_c0" to=":87_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_c1" to=":87_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_c2" to=":87_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_w0" to=":87_c2" fromLane="0" toLane="0" tl="87" linkIndex="8" dir="s" state="M"/>
    <connection from=":87_w0" to="264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="88" to=":87_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_w1" to=":87_c0" fromLane="0" toLane="0" tl="87" linkIndex="6" dir="s" state="M"/>
    <connection from=":87_w1" to="-88" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="96" to=":87_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_w2" to=":87_c1" fromLane="0" toLane="0" tl="87" linkIndex="7" dir="s" state="M"/>
    <connection from=":87_w2" to="-96" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-264" to=":87_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":92_c0" to=":92_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":92_c1" to=":92_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":92_c2" to=":92_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":92_c3" to=":92_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":92_w0" to=":92_c3" fromLane="0" toLane="0" tl="92" linkIndex="16" dir="s" state="M"/>
    <connection from=":92_w0" to="230" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="93" to=":92_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":92_w1" to=":92_c0" fromLane="0" toLane="0" tl="92" linkIndex="13" dir="s" state="M"/>
    <connection from=":92_w1" to="-93" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-226" to=":92_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":92_w2" to=":92_c1" fromLane="0" toLane="0" tl="92" linkIndex="14" dir="s" state="M"/>
    <connection from=":92_w2" to="226" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-232" to=":92_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":92_w3" to=":92_c2" fromLane="0" toLane="0" tl="92" linkIndex="15" dir="s" state="M"/>
    <connection from=":92_w3" to="232" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-230" to=":92_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
