<?xml version="1.0" encoding="UTF-8"?>


<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="365.00,428.47" convBoundary="0.00,0.00,815.00,856.94" origBoundary="-364.06,-427.98,450.00,427.98" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="5.93" length="9.10" shape="363.55,444.72 362.40,442.37 360.86,441.21 358.93,441.24 356.61,442.47"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="25.22" shape="363.55,444.72 360.82,437.51 357.93,432.59 354.23,428.76 349.09,424.82"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="13.89" length="32.16" shape="363.55,444.72 361.16,434.96 360.65,426.69 361.60,419.30 363.55,412.21"/>
        <lane id=":A1_2_1" index="1" speed="13.89" length="32.16" shape="366.59,443.74 364.20,434.28 363.70,426.69 364.64,419.98 366.60,413.20"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="9.49" length="7.79" shape="369.64,442.75 368.15,435.10"/>
    </edge>
    <edge id=":A1_29" function="internal">
        <lane id=":A1_29_0" index="0" speed="9.49" length="17.49" shape="368.15,435.10 369.39,429.64 373.34,426.36 380.01,425.27"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="5.94" length="9.10" shape="380.01,434.87 377.42,435.24 375.84,436.34 375.27,438.19 375.72,440.77"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="13.89" length="25.22" shape="380.01,434.87 372.31,435.23 366.73,436.47 361.95,438.80 356.61,442.47"/>
        <lane id=":A1_6_1" index="1" speed="13.89" length="27.22" shape="380.01,431.67 371.59,432.13 365.42,433.57 360.23,436.12 354.73,439.88"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="13.89" length="31.27" shape="380.01,431.67 369.99,431.43 361.96,430.45 355.23,428.37 349.09,424.82"/>
        <lane id=":A1_8_1" index="1" speed="13.89" length="31.27" shape="380.01,428.47 370.35,428.32 362.96,427.55 356.84,425.69 350.98,422.23"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="9.49" length="7.79" shape="380.01,428.47 372.28,427.52"/>
    </edge>
    <edge id=":A1_30" function="internal">
        <lane id=":A1_30_0" index="0" speed="9.49" length="17.49" shape="372.28,427.52 367.47,424.65 365.58,419.88 366.60,413.20"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="5.93" length="9.10" shape="375.73,416.17 375.28,418.75 375.84,420.59 377.42,421.70 380.01,422.07"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="13.89" length="25.22" shape="375.73,416.17 373.69,423.61 373.14,429.29 373.89,434.56 375.72,440.77"/>
        <lane id=":A1_12_1" index="1" speed="13.89" length="27.21" shape="372.68,415.18 370.52,423.33 369.98,429.64 370.80,435.37 372.68,441.76"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="13.89" length="31.27" shape="372.68,415.18 369.36,424.64 365.95,431.97 361.89,437.73 356.61,442.47"/>
        <lane id=":A1_14_1" index="1" speed="13.89" length="31.27" shape="369.64,414.19 366.51,423.34 363.50,430.13 359.83,435.37 354.73,439.88"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="9.49" length="4.57" shape="369.64,414.19 367.71,418.33"/>
    </edge>
    <edge id=":A1_31" function="internal">
        <lane id=":A1_31_0" index="0" speed="9.49" length="20.71" shape="367.71,418.33 366.35,421.25 362.14,424.94 357.01,425.27 350.98,422.23"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="5.94" length="9.10" shape="356.62,414.47 358.93,415.69 360.86,415.73 362.40,414.57 363.55,412.21"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="13.89" length="25.22" shape="356.62,414.47 363.07,418.70 368.30,420.98 373.54,421.90 380.01,422.07"/>
        <lane id=":A1_18_1" index="1" speed="13.89" length="27.21" shape="354.74,417.05 361.82,421.63 367.66,424.09 373.36,425.08 380.01,425.27"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" speed="13.89" length="31.27" shape="354.74,417.05 362.70,423.14 368.62,428.65 372.85,434.29 375.72,440.77"/>
        <lane id=":A1_20_1" index="1" speed="13.89" length="31.27" shape="352.86,419.64 360.59,425.44 366.11,430.41 369.97,435.52 372.68,441.76"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="9.49" length="3.25" shape="352.86,419.64 355.23,421.86"/>
    </edge>
    <edge id=":A1_32" function="internal">
        <lane id=":A1_32_0" index="0" speed="9.49" length="22.03" shape="355.23,421.86 358.55,424.96 360.76,430.10 359.49,435.08 354.73,439.88"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="5.94" length="9.10" shape="349.09,432.11 350.97,430.29 351.60,428.47 350.98,426.64 349.09,424.82"/>
    </edge>
    <edge id=":A1_24" function="internal">
        <lane id=":A1_24_0" index="0" speed="13.89" length="25.22" shape="349.09,432.11 355.11,427.29 358.90,423.02 361.39,418.32 363.55,412.21"/>
        <lane id=":A1_24_1" index="1" speed="13.89" length="27.21" shape="350.97,434.70 357.51,429.39 361.66,424.59 364.37,419.48 366.60,413.20"/>
    </edge>
    <edge id=":A1_26" function="internal">
        <lane id=":A1_26_0" index="0" speed="13.89" length="31.28" shape="350.97,434.70 359.22,429.01 366.29,425.08 372.96,422.80 380.01,422.07"/>
        <lane id=":A1_26_1" index="1" speed="13.89" length="31.28" shape="352.85,437.29 360.76,431.73 367.19,428.01 373.24,425.92 380.01,425.27"/>
    </edge>
    <edge id=":A1_28" function="internal">
        <lane id=":A1_28_0" index="0" speed="9.49" length="25.28" shape="352.85,437.29 359.67,433.52 365.24,433.01 369.58,435.75 372.68,441.76"/>
    </edge>
    <edge id=":A1B1.90.00_0" function="internal">
        <lane id=":A1B1.90.00_0_0" index="0" speed="13.89" length="8.27" shape="451.00,422.07 459.00,422.07"/>
        <lane id=":A1B1.90.00_0_1" index="1" speed="13.89" length="8.27" shape="451.00,425.27 459.00,425.27"/>
        <lane id=":A1B1.90.00_0_2" index="2" speed="13.89" length="8.27" shape="451.00,425.27 453.46,425.77 455.00,426.87 456.54,427.97 459.00,428.47"/>
    </edge>
    <edge id=":A1B2.90.00_0" function="internal">
        <lane id=":A1B2.90.00_0_0" index="0" speed="13.89" length="8.27" shape="397.66,508.28 400.13,515.89"/>
        <lane id=":A1B2.90.00_0_1" index="1" speed="13.89" length="8.27" shape="394.62,509.27 397.09,516.88"/>
        <lane id=":A1B2.90.00_0_2" index="2" speed="13.89" length="8.27" shape="394.62,509.27 394.90,511.77 394.33,513.57 393.76,515.37 394.05,517.87"/>
    </edge>
    <edge id=":A1B3.90.00_0" function="internal">
        <lane id=":A1B3.90.00_0_0" index="0" speed="13.89" length="8.27" shape="299.19,484.19 292.72,488.90"/>
        <lane id=":A1B3.90.00_0_1" index="1" speed="13.89" length="8.27" shape="297.30,481.60 290.84,486.31"/>
        <lane id=":A1B3.90.00_0_2" index="2" speed="13.89" length="8.27" shape="297.30,481.60 295.02,482.65 293.13,482.66 291.24,482.68 288.96,483.72"/>
    </edge>
    <edge id=":A1B4.90.00_0" function="internal">
        <lane id=":A1B4.90.00_0_0" index="0" speed="13.89" length="8.27" shape="291.66,383.09 285.19,378.39"/>
        <lane id=":A1B4.90.00_0_1" index="1" speed="13.89" length="8.27" shape="293.55,380.51 287.07,375.80"/>
        <lane id=":A1B4.90.00_0_2" index="2" speed="13.89" length="8.27" shape="293.55,380.51 291.85,378.65 291.25,376.86 290.65,375.07 288.95,373.21"/>
    </edge>
    <edge id=":A1B5.90.00_0" function="internal">
        <lane id=":A1B5.90.00_0_0" index="0" speed="13.89" length="8.27" shape="385.49,344.70 387.96,337.09"/>
        <lane id=":A1B5.90.00_0_1" index="1" speed="13.89" length="8.27" shape="388.53,345.69 391.00,338.08"/>
        <lane id=":A1B5.90.00_0_2" index="2" speed="13.89" length="8.27" shape="388.53,345.69 389.77,343.50 391.29,342.38 392.81,341.26 394.04,339.07"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="12.91" length="20.07" shape="523.07,434.87 520.36,435.70 517.04,438.19 513.12,442.35 508.59,448.17"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="27.78" shape="523.07,434.87 495.29,434.87"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="27.78" shape="523.07,431.67 495.29,431.67"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="13.89" length="4.82" shape="523.07,428.47 518.30,427.76"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="13.89" length="22.47" shape="518.30,427.76 517.17,427.59 511.49,424.96 506.05,420.56 500.83,414.41"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="12.91" length="20.07" shape="508.59,408.77 513.12,414.59 517.04,418.74 520.36,421.24 523.07,422.07"/>
        <lane id=":B1_4_1" index="1" speed="13.80" length="23.04" shape="506.01,410.65 511.05,417.05 515.58,421.62 519.59,424.36 523.07,425.27"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="13.89" length="38.40" shape="506.01,410.65 510.86,419.56 512.48,428.47 510.86,437.38 506.01,446.29"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="8.99" length="7.79" shape="503.42,412.53 506.64,419.46 506.63,419.61"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="8.99" length="19.13" shape="506.63,419.61 506.23,425.60 502.39,429.99 495.29,431.67"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="5.57" length="9.38" shape="495.29,422.07 498.16,421.71 499.60,420.63 499.63,418.82 498.24,416.29"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="27.78" shape="495.29,422.07 523.07,422.07"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="27.78" shape="495.29,425.27 523.07,425.27"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="8.99" length="3.73" shape="495.29,428.47 498.95,429.19"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="8.99" length="23.19" shape="498.95,429.19 502.80,429.94 507.53,433.88 508.82,439.56 506.01,446.29"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="5.57" length="9.38" shape="498.24,440.65 499.63,438.12 499.60,436.31 498.16,435.23 495.29,434.87"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.11" length="30.30" shape="500.83,442.53 504.66,435.50 505.93,428.47 504.66,421.44 500.83,414.41"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="13.89" length="13.72" shape="500.83,442.53 507.79,433.58 509.42,431.85"/>
        <lane id=":B1_14_1" index="1" speed="13.89" length="4.37" shape="503.42,444.41 506.08,440.94"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="13.89" length="17.13" shape="509.42,431.85 513.82,427.18 518.91,423.35 523.07,422.07"/>
        <lane id=":B1_19_1" index="1" speed="13.89" length="23.54" shape="506.08,440.94 509.86,436.04 515.28,430.05 519.69,426.47 523.07,425.27"/>
    </edge>
    <edge id=":B1A1.90.00_0" function="internal">
        <lane id=":B1A1.90.00_0_0" index="0" speed="13.89" length="8.27" shape="429.00,434.87 421.00,434.87"/>
        <lane id=":B1A1.90.00_0_1" index="1" speed="13.89" length="8.27" shape="429.00,431.67 421.00,431.67"/>
        <lane id=":B1A1.90.00_0_2" index="2" speed="13.89" length="8.27" shape="429.00,431.67 426.54,431.17 425.00,430.07 423.46,428.97 421.00,428.47"/>
    </edge>
    <edge id=":B1B2.116.34_0" function="internal">
        <lane id=":B1B2.116.34_0_0" index="0" speed="13.89" length="8.27" shape="454.14,523.12 449.44,529.59"/>
        <lane id=":B1B2.116.34_0_1" index="1" speed="13.89" length="8.27" shape="451.56,521.23 446.85,527.71"/>
        <lane id=":B1B2.116.34_0_2" index="2" speed="13.89" length="8.27" shape="451.56,521.23 449.70,522.93 447.91,523.53 446.12,524.13 444.26,525.83"/>
    </edge>
    <edge id=":B1B5.116.34_0" function="internal">
        <lane id=":B1B5.116.34_0_0" index="0" speed="13.89" length="8.27" shape="443.79,341.35 439.09,334.88"/>
        <lane id=":B1B5.116.34_0_1" index="1" speed="13.89" length="8.27" shape="446.38,339.47 441.68,332.99"/>
        <lane id=":B1B5.116.34_0_2" index="2" speed="13.89" length="8.27" shape="446.38,339.47 445.33,337.18 445.32,335.29 445.31,333.40 444.26,331.11"/>
    </edge>
    <edge id=":B1C1.90.00_0" function="internal">
        <lane id=":B1C1.90.00_0_0" index="0" speed="13.89" length="8.27" shape="601.00,422.07 609.00,422.07"/>
        <lane id=":B1C1.90.00_0_1" index="1" speed="13.89" length="8.27" shape="601.00,425.27 609.00,425.27"/>
        <lane id=":B1C1.90.00_0_2" index="2" speed="13.89" length="8.27" shape="601.00,425.27 603.46,425.77 605.00,426.87 606.54,427.97 609.00,428.47"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="12.91" length="20.07" shape="407.76,580.79 406.13,578.47 402.73,576.08 397.57,573.64 390.64,571.13"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="27.78" shape="407.76,580.79 399.18,554.37"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="27.78" shape="410.80,579.80 402.22,553.38"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="13.89" length="4.82" shape="413.85,578.81 413.05,574.06"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="13.89" length="22.47" shape="413.05,574.06 412.86,572.93 413.61,566.72 416.11,560.18 420.34,553.31"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="12.91" length="20.08" shape="428.11,558.95 423.97,565.06 421.23,570.08 419.89,574.00 419.93,576.84"/>
        <lane id=":B2_4_1" index="1" speed="13.81" length="23.04" shape="425.52,557.07 421.00,563.85 418.05,569.57 416.68,574.23 416.89,577.83"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="13.89" length="38.40" shape="425.52,557.07 418.55,564.44 410.58,568.73 401.60,569.95 391.63,568.08"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="8.99" length="7.78" shape="422.93,555.19 417.33,560.40 417.20,560.43"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="8.99" length="19.14" shape="417.20,560.43 411.37,561.91 406.01,559.61 402.22,553.38"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="5.57" length="9.38" shape="411.35,550.41 412.58,553.03 414.06,554.07 415.78,553.53 417.76,551.43"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="27.78" shape="411.35,550.41 419.93,576.84"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="27.78" shape="408.31,551.40 416.89,577.83"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="8.99" length="3.73" shape="405.26,552.39 405.71,556.09"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="8.99" length="23.19" shape="405.71,556.09 406.18,559.98 403.90,565.70 398.89,568.68 391.63,568.08"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="5.57" length="9.38" shape="394.59,558.95 397.43,559.49 399.14,558.91 399.72,557.20 399.18,554.37"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.11" length="30.30" shape="393.60,562.00 401.47,563.47 408.55,562.51 414.84,559.13 420.34,553.31"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="13.89" length="13.72" shape="393.60,562.00 404.27,565.85 406.42,566.87"/>
        <lane id=":B2_14_1" index="1" speed="13.89" length="4.38" shape="392.62,565.04 396.74,566.51"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="13.89" length="17.14" shape="406.42,566.87 412.21,569.61 417.43,573.27 419.93,576.84"/>
        <lane id=":B2_19_1" index="1" speed="13.89" length="23.54" shape="396.74,566.51 402.57,568.58 409.93,571.89 414.71,574.97 416.89,577.83"/>
    </edge>
    <edge id=":B2A1.90.00_0" function="internal">
        <lane id=":B2A1.90.00_0_0" index="0" speed="13.89" length="8.27" shape="378.69,491.32 376.22,483.71"/>
        <lane id=":B2A1.90.00_0_1" index="1" speed="13.89" length="8.27" shape="381.73,490.33 379.26,482.72"/>
        <lane id=":B2A1.90.00_0_2" index="2" speed="13.89" length="8.27" shape="381.73,490.33 381.45,487.83 382.02,486.03 382.59,484.23 382.30,481.73"/>
    </edge>
    <edge id=":B2B1.116.34_0" function="internal">
        <lane id=":B2B1.116.34_0_0" index="0" speed="13.89" length="8.27" shape="472.21,476.48 476.91,470.01"/>
        <lane id=":B2B1.116.34_0_1" index="1" speed="13.89" length="8.27" shape="474.79,478.37 479.50,471.89"/>
        <lane id=":B2B1.116.34_0_2" index="2" speed="13.89" length="8.27" shape="474.79,478.37 476.65,476.67 478.44,476.07 480.23,475.47 482.09,473.77"/>
    </edge>
    <edge id=":B2B3.116.34_0" function="internal">
        <lane id=":B2B3.116.34_0_0" index="0" speed="13.89" length="8.27" shape="302.53,542.50 294.92,540.03"/>
        <lane id=":B2B3.116.34_0_1" index="1" speed="13.89" length="8.27" shape="303.52,539.46 295.91,536.99"/>
        <lane id=":B2B3.116.34_0_2" index="2" speed="13.89" length="8.27" shape="303.52,539.46 301.33,538.22 300.21,536.70 299.09,535.18 296.90,533.95"/>
    </edge>
    <edge id=":B2C2.90.00_0" function="internal">
        <lane id=":B2C2.90.00_0_0" index="0" speed="13.89" length="8.27" shape="444.01,650.94 446.48,658.55"/>
        <lane id=":B2C2.90.00_0_1" index="1" speed="13.89" length="8.27" shape="440.97,651.93 443.44,659.54"/>
        <lane id=":B2C2.90.00_0_2" index="2" speed="13.89" length="8.27" shape="440.97,651.93 441.25,654.43 440.68,656.23 440.11,658.03 440.40,660.53"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="12.91" length="20.07" shape="260.40,528.82 253.32,526.77 247.70,525.71 243.55,525.64 240.87,526.57"/>
        <lane id=":B3_0_1" index="1" speed="13.80" length="23.04" shape="261.39,525.77 253.55,523.57 247.20,522.53 242.35,522.67 238.99,523.98"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="13.89" length="38.41" shape="261.39,525.77 252.23,521.42 245.69,515.16 241.76,507.00 240.45,496.93"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="8.99" length="7.79" shape="262.38,522.73 255.70,519.01 255.62,518.89"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="8.99" length="19.14" shape="255.62,518.89 252.42,513.81 252.95,507.99 257.71,502.47"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="5.57" length="9.39" shape="263.35,510.23 261.25,512.21 260.71,513.94 261.75,515.41 264.36,516.64"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="13.89" length="27.79" shape="263.35,510.23 240.87,526.57"/>
        <lane id=":B3_5_1" index="1" speed="13.89" length="27.79" shape="261.47,507.65 238.99,523.98"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="8.99" length="3.73" shape="259.59,505.06 256.20,506.63"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="8.99" length="23.19" shape="256.20,506.63 252.66,508.28 246.52,507.87 242.13,504.03 240.45,496.93"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="5.57" length="9.38" shape="250.05,496.93 250.41,499.80 251.49,501.24 253.30,501.27 255.83,499.88"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.11" length="30.30" shape="246.85,496.93 247.88,504.87 250.98,511.31 256.14,516.25 263.37,519.69"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="13.89" length="13.73" shape="246.85,496.93 246.48,508.27 246.17,510.63"/>
        <lane id=":B3_10_1" index="1" speed="13.89" length="4.38" shape="243.65,496.93 243.53,501.31"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="13.89" length="17.14" shape="246.17,510.63 245.36,516.99 243.49,523.08 240.87,526.57"/>
        <lane id=":B3_18_1" index="1" speed="13.89" length="23.54" shape="243.53,501.31 243.36,507.50 242.48,515.52 241.03,521.02 238.99,523.98"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="12.91" length="20.08" shape="233.35,516.21 235.05,513.94 236.27,509.97 237.01,504.30 237.25,496.93"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="13.89" length="27.79" shape="233.35,516.21 255.83,499.88"/>
        <lane id=":B3_13_1" index="1" speed="13.89" length="27.79" shape="235.23,518.80 257.71,502.47"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="13.89" length="4.82" shape="237.11,521.39 241.38,519.16"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="13.89" length="22.47" shape="241.38,519.16 242.40,518.63 248.54,517.43 255.53,517.78 263.37,519.69"/>
    </edge>
    <edge id=":B3A1.90.00_0" function="internal">
        <lane id=":B3A1.90.00_0_0" index="0" speed="13.89" length="8.27" shape="309.46,460.91 315.93,456.21"/>
        <lane id=":B3A1.90.00_0_1" index="1" speed="13.89" length="8.27" shape="311.34,463.50 317.82,458.80"/>
        <lane id=":B3A1.90.00_0_2" index="2" speed="13.89" length="8.27" shape="311.34,463.50 313.63,462.45 315.52,462.44 317.41,462.43 319.70,461.38"/>
    </edge>
    <edge id=":B3B2.116.34_0" function="internal">
        <lane id=":B3B2.116.34_0_0" index="0" speed="13.89" length="8.27" shape="352.46,545.27 360.07,547.74"/>
        <lane id=":B3B2.116.34_0_1" index="1" speed="13.89" length="8.27" shape="351.47,548.31 359.08,550.78"/>
        <lane id=":B3B2.116.34_0_2" index="2" speed="13.89" length="8.27" shape="351.47,548.31 353.66,549.55 354.78,551.07 355.90,552.59 358.09,553.82"/>
    </edge>
    <edge id=":B3B4.116.34_0" function="internal">
        <lane id=":B3B4.116.34_0_0" index="0" speed="13.89" length="8.27" shape="237.25,404.30 237.25,396.30"/>
        <lane id=":B3B4.116.34_0_1" index="1" speed="13.89" length="8.27" shape="240.45,404.30 240.45,396.30"/>
        <lane id=":B3B4.116.34_0_2" index="2" speed="13.89" length="8.27" shape="240.45,404.30 240.95,401.84 242.05,400.30 243.15,398.76 243.65,396.30"/>
    </edge>
    <edge id=":B3C3.90.00_0" function="internal">
        <lane id=":B3C3.90.00_0_0" index="0" speed="13.89" length="8.27" shape="177.83,572.36 171.36,577.06"/>
        <lane id=":B3C3.90.00_0_1" index="1" speed="13.89" length="8.27" shape="175.95,569.77 169.47,574.48"/>
        <lane id=":B3C3.90.00_0_2" index="2" speed="13.89" length="8.27" shape="175.95,569.77 173.66,570.82 171.77,570.83 169.88,570.84 167.59,571.89"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="12.91" length="20.08" shape="237.25,360.00 237.01,352.64 236.27,346.97 235.06,343.00 233.35,340.73"/>
        <lane id=":B4_0_1" index="1" speed="13.80" length="23.04" shape="240.45,360.00 240.12,351.86 239.15,345.50 237.51,340.93 235.23,338.14"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="13.89" length="38.40" shape="240.45,360.00 241.76,349.94 245.69,341.78 252.23,335.52 261.39,331.17"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="8.99" length="7.79" shape="243.65,360.00 245.12,352.50 245.21,352.39"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="8.99" length="19.13" shape="245.21,352.39 249.06,347.77 254.74,346.48 261.47,349.30"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="5.57" length="9.38" shape="255.83,357.06 253.30,355.67 251.49,355.70 250.41,357.14 250.05,360.00"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="13.89" length="27.78" shape="255.83,357.06 233.35,340.73"/>
        <lane id=":B4_5_1" index="1" speed="13.89" length="27.78" shape="257.71,354.47 235.23,338.14"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="8.99" length="3.72" shape="259.59,351.88 257.06,349.16"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" speed="8.99" length="23.20" shape="257.06,349.16 254.38,346.28 252.87,340.32 255.16,334.96 261.39,331.17"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="5.57" length="9.38" shape="264.36,340.30 261.75,341.53 260.71,343.01 261.24,344.73 263.35,346.71"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="13.11" length="30.29" shape="263.37,337.26 256.14,340.69 250.98,345.63 247.88,352.07 246.85,360.00"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="13.89" length="13.72" shape="263.37,337.26 252.48,340.40 250.14,340.85"/>
        <lane id=":B4_10_1" index="1" speed="13.89" length="4.38" shape="262.38,334.21 258.18,335.45"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" speed="13.89" length="17.14" shape="250.14,340.85 243.84,342.03 237.47,342.14 233.35,340.73"/>
        <lane id=":B4_18_1" index="1" speed="13.89" length="23.53" shape="258.18,335.45 252.25,337.20 244.34,338.85 238.67,339.17 235.23,338.14"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="12.91" length="20.07" shape="240.87,330.38 243.55,331.30 247.70,331.23 253.32,330.17 260.40,328.13"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="13.89" length="27.78" shape="240.87,330.38 263.35,346.71"/>
        <lane id=":B4_13_1" index="1" speed="13.89" length="27.78" shape="238.99,332.97 261.47,349.30"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="13.89" length="4.82" shape="237.11,335.55 240.55,338.93"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" speed="13.89" length="22.47" shape="240.55,338.93 241.37,339.74 244.42,345.20 246.24,351.96 246.85,360.00"/>
    </edge>
    <edge id=":B4A1.90.00_0" function="internal">
        <lane id=":B4A1.90.00_0_0" index="0" speed="13.89" length="8.27" shape="316.99,385.68 323.46,390.38"/>
        <lane id=":B4A1.90.00_0_1" index="1" speed="13.89" length="8.27" shape="315.10,388.26 321.58,392.97"/>
        <lane id=":B4A1.90.00_0_2" index="2" speed="13.89" length="8.27" shape="315.10,388.26 316.80,390.12 317.40,391.91 318.00,393.70 319.70,395.56"/>
    </edge>
    <edge id=":B4B3.116.34_0" function="internal">
        <lane id=":B4B3.116.34_0_0" index="0" speed="13.89" length="8.27" shape="250.05,452.64 250.05,460.64"/>
        <lane id=":B4B3.116.34_0_1" index="1" speed="13.89" length="8.27" shape="246.85,452.64 246.85,460.64"/>
        <lane id=":B4B3.116.34_0_2" index="2" speed="13.89" length="8.27" shape="246.85,452.64 246.35,455.10 245.25,456.64 244.15,458.18 243.65,460.64"/>
    </edge>
    <edge id=":B4B5.116.34_0" function="internal">
        <lane id=":B4B5.116.34_0_0" index="0" speed="13.89" length="8.27" shape="348.50,299.50 356.11,297.03"/>
        <lane id=":B4B5.116.34_0_1" index="1" speed="13.89" length="8.27" shape="349.49,302.54 357.10,300.07"/>
        <lane id=":B4B5.116.34_0_2" index="2" speed="13.89" length="8.27" shape="349.49,302.54 351.99,302.26 353.79,302.83 355.59,303.40 358.09,303.11"/>
    </edge>
    <edge id=":B4C4.90.00_0" function="internal">
        <lane id=":B4C4.90.00_0_0" index="0" speed="13.89" length="8.27" shape="170.30,294.93 163.83,290.23"/>
        <lane id=":B4C4.90.00_0_1" index="1" speed="13.89" length="8.27" shape="172.19,292.34 165.71,287.64"/>
        <lane id=":B4C4.90.00_0_2" index="2" speed="13.89" length="8.27" shape="172.19,292.34 170.49,290.49 169.89,288.70 169.29,286.91 167.59,285.05"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="5.57" length="9.38" shape="417.75,305.51 415.78,303.40 414.05,302.87 412.58,303.91 411.35,306.52"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="13.11" length="30.30" shape="420.34,303.63 414.84,297.81 408.55,294.43 401.47,293.47 393.60,294.94"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="13.89" length="13.72" shape="420.34,303.63 413.98,294.24 412.84,292.15"/>
        <lane id=":B5_2_1" index="1" speed="13.89" length="4.38" shape="422.93,301.75 420.45,298.13"/>
    </edge>
    <edge id=":B5_16" function="internal">
        <lane id=":B5_16_0" index="0" speed="13.89" length="17.13" shape="412.84,292.15 409.77,286.53 407.69,280.50 407.76,276.15"/>
        <lane id=":B5_16_1" index="1" speed="13.89" length="23.52" shape="420.45,298.13 416.96,293.03 412.95,286.02 410.90,280.73 410.81,277.14"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="12.91" length="20.07" shape="419.94,280.10 419.89,282.94 421.24,286.86 423.98,291.88 428.11,297.98"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="13.89" length="27.78" shape="419.94,280.10 411.35,306.52"/>
        <lane id=":B5_5_1" index="1" speed="13.89" length="27.78" shape="416.89,279.12 408.31,305.54"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="13.89" length="4.82" shape="413.85,278.13 411.70,282.45"/>
    </edge>
    <edge id=":B5_17" function="internal">
        <lane id=":B5_17_0" index="0" speed="13.89" length="22.47" shape="411.70,282.45 411.19,283.47 406.93,288.05 401.07,291.88 393.60,294.94"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="12.91" length="20.08" shape="390.64,285.81 397.57,283.30 402.74,280.85 406.13,278.47 407.76,276.15"/>
        <lane id=":B5_8_1" index="1" speed="13.80" length="23.04" shape="391.62,288.85 399.27,286.03 405.01,283.13 408.86,280.17 410.81,277.14"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" speed="13.89" length="38.40" shape="391.62,288.85 401.60,286.99 410.57,288.20 418.55,292.49 425.52,299.86"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="8.99" length="7.79" shape="392.61,291.90 400.20,290.98 400.34,291.03"/>
    </edge>
    <edge id=":B5_18" function="internal">
        <lane id=":B5_18_0" index="0" speed="8.99" length="19.13" shape="400.34,291.03 405.92,293.26 408.90,298.27 408.31,305.54"/>
    </edge>
    <edge id=":B5_12" function="internal">
        <lane id=":B5_12_0" index="0" speed="5.57" length="9.38" shape="399.18,302.57 399.72,299.74 399.13,298.03 397.42,297.44 394.59,297.98"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" speed="13.89" length="27.78" shape="399.18,302.57 407.76,276.15"/>
        <lane id=":B5_13_1" index="1" speed="13.89" length="27.78" shape="402.22,303.56 410.81,277.14"/>
    </edge>
    <edge id=":B5_15" function="internal">
        <lane id=":B5_15_0" index="0" speed="8.99" length="3.73" shape="405.26,304.55 407.08,301.29"/>
    </edge>
    <edge id=":B5_19" function="internal">
        <lane id=":B5_19_0" index="0" speed="8.99" length="23.20" shape="407.08,301.29 408.98,297.87 414.18,294.58 419.99,295.11 425.52,299.86"/>
    </edge>
    <edge id=":B5A1.90.00_0" function="internal">
        <lane id=":B5A1.90.00_0_0" index="0" speed="13.89" length="8.27" shape="390.86,369.58 388.39,377.19"/>
        <lane id=":B5A1.90.00_0_1" index="1" speed="13.89" length="8.27" shape="387.82,368.59 385.35,376.20"/>
        <lane id=":B5A1.90.00_0_2" index="2" speed="13.89" length="8.27" shape="387.82,368.59 386.58,370.78 385.06,371.90 383.54,373.02 382.31,375.21"/>
    </edge>
    <edge id=":B5B1.116.34_0" function="internal">
        <lane id=":B5B1.116.34_0_0" index="0" speed="13.89" length="8.27" shape="482.56,372.93 487.26,379.40"/>
        <lane id=":B5B1.116.34_0_1" index="1" speed="13.89" length="8.27" shape="479.97,374.81 484.67,381.29"/>
        <lane id=":B5B1.116.34_0_2" index="2" speed="13.89" length="8.27" shape="479.97,374.81 481.02,377.10 481.03,378.99 481.04,380.88 482.09,383.17"/>
    </edge>
    <edge id=":B5B4.116.34_0" function="internal">
        <lane id=":B5B4.116.34_0_0" index="0" speed="13.89" length="8.27" shape="306.49,326.61 298.88,329.08"/>
        <lane id=":B5B4.116.34_0_1" index="1" speed="13.89" length="8.27" shape="305.50,323.57 297.89,326.04"/>
        <lane id=":B5B4.116.34_0_2" index="2" speed="13.89" length="8.27" shape="305.50,323.57 303.00,323.85 301.20,323.28 299.40,322.71 296.90,323.00"/>
    </edge>
    <edge id=":B5C5.90.00_0" function="internal">
        <lane id=":B5C5.90.00_0_0" index="0" speed="13.89" length="8.27" shape="431.84,202.04 434.31,194.43"/>
        <lane id=":B5C5.90.00_0_1" index="1" speed="13.89" length="8.27" shape="434.88,203.03 437.35,195.42"/>
        <lane id=":B5C5.90.00_0_2" index="2" speed="13.89" length="8.27" shape="434.88,203.03 436.12,200.84 437.64,199.72 439.16,198.60 440.39,196.41"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="12.91" length="20.07" shape="673.07,434.87 670.36,435.70 667.04,438.19 663.12,442.35 658.59,448.17"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="27.78" shape="673.07,434.87 645.29,434.87"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="27.78" shape="673.07,431.67 645.29,431.67"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="13.89" length="4.82" shape="673.07,428.47 668.30,427.76"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="13.89" length="22.47" shape="668.30,427.76 667.17,427.59 661.49,424.96 656.05,420.56 650.83,414.41"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="12.91" length="20.07" shape="658.59,408.77 663.12,414.59 667.04,418.74 670.36,421.24 673.07,422.07"/>
        <lane id=":C1_4_1" index="1" speed="13.80" length="23.04" shape="656.01,410.65 661.05,417.05 665.58,421.62 669.59,424.36 673.07,425.27"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="13.89" length="38.40" shape="656.01,410.65 660.86,419.56 662.48,428.47 660.86,437.38 656.00,446.29"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="8.99" length="7.79" shape="653.42,412.53 656.64,419.46 656.63,419.61"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="8.99" length="19.13" shape="656.63,419.61 656.23,425.61 652.39,429.99 645.29,431.67"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="5.57" length="9.38" shape="645.29,422.07 648.16,421.71 649.60,420.63 649.63,418.82 648.24,416.29"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="27.78" shape="645.29,422.07 673.07,422.07"/>
        <lane id=":C1_9_1" index="1" speed="13.89" length="27.78" shape="645.29,425.27 673.07,425.27"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="8.99" length="3.73" shape="645.29,428.47 648.95,429.19"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="8.99" length="23.19" shape="648.95,429.19 652.80,429.94 657.53,433.88 658.82,439.56 656.00,446.29"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="5.57" length="9.38" shape="648.24,440.65 649.63,438.12 649.60,436.31 648.16,435.23 645.29,434.87"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.11" length="30.30" shape="650.83,442.53 654.66,435.50 655.93,428.47 654.66,421.44 650.83,414.41"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="13.89" length="13.72" shape="650.83,442.53 657.79,433.58 659.42,431.85"/>
        <lane id=":C1_14_1" index="1" speed="13.89" length="4.37" shape="653.42,444.41 656.08,440.94"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="13.89" length="17.13" shape="659.42,431.85 663.82,427.18 668.91,423.35 673.07,422.07"/>
        <lane id=":C1_19_1" index="1" speed="13.89" length="23.54" shape="656.08,440.94 659.86,436.04 665.28,430.05 669.69,426.47 673.07,425.27"/>
    </edge>
    <edge id=":C1B1.90.00_0" function="internal">
        <lane id=":C1B1.90.00_0_0" index="0" speed="13.89" length="8.27" shape="579.00,434.87 571.00,434.87"/>
        <lane id=":C1B1.90.00_0_1" index="1" speed="13.89" length="8.27" shape="579.00,431.67 571.00,431.67"/>
        <lane id=":C1B1.90.00_0_2" index="2" speed="13.89" length="8.27" shape="579.00,431.67 576.54,431.17 575.00,430.07 573.46,428.97 571.00,428.47"/>
    </edge>
    <edge id=":C1C2.292.67_0" function="internal">
        <lane id=":C1C2.292.67_0_0" index="0" speed="13.89" length="8.27" shape="500.50,665.77 495.80,672.25"/>
        <lane id=":C1C2.292.67_0_1" index="1" speed="13.89" length="8.27" shape="497.91,663.89 493.21,670.37"/>
        <lane id=":C1C2.292.67_0_2" index="2" speed="13.89" length="8.27" shape="497.91,663.89 496.06,665.59 494.26,666.19 492.47,666.79 490.62,668.49"/>
    </edge>
    <edge id=":C1C5.292.67_0" function="internal">
        <lane id=":C1C5.292.67_0_0" index="0" speed="13.89" length="8.27" shape="490.15,198.69 485.44,192.22"/>
        <lane id=":C1C5.292.67_0_1" index="1" speed="13.89" length="8.27" shape="492.74,196.80 488.03,190.34"/>
        <lane id=":C1C5.292.67_0_2" index="2" speed="13.89" length="8.27" shape="492.74,196.80 491.69,194.52 491.68,192.63 491.66,190.74 490.62,188.46"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="12.91" length="20.08" shape="454.11,723.45 452.48,721.13 449.09,718.74 443.92,716.30 436.99,713.79"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="27.78" shape="454.11,723.45 445.53,697.03"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="27.78" shape="457.15,722.46 448.57,696.04"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="13.89" length="4.82" shape="460.20,721.48 459.40,716.72"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="13.89" length="22.47" shape="459.40,716.72 459.21,715.59 459.96,709.38 462.46,702.84 466.69,695.97"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="12.91" length="20.08" shape="474.46,701.62 470.33,707.72 467.58,712.74 466.24,716.66 466.28,719.50"/>
        <lane id=":C2_4_1" index="1" speed="13.80" length="23.04" shape="471.87,699.73 467.35,706.51 464.40,712.23 463.03,716.89 463.24,720.49"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="13.89" length="38.40" shape="471.87,699.73 464.90,707.10 456.93,711.39 447.95,712.61 437.98,710.74"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="8.99" length="7.79" shape="469.28,697.85 463.69,703.06 463.55,703.09"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="8.99" length="19.14" shape="463.55,703.09 457.72,704.57 452.36,702.27 448.57,696.04"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="5.57" length="9.38" shape="457.70,693.07 458.93,695.68 460.41,696.73 462.13,696.19 464.11,694.09"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="27.78" shape="457.70,693.07 466.28,719.50"/>
        <lane id=":C2_9_1" index="1" speed="13.89" length="27.78" shape="454.66,694.06 463.24,720.49"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="8.99" length="3.73" shape="451.61,695.05 452.06,698.75"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="8.99" length="23.19" shape="452.06,698.75 452.53,702.64 450.25,708.35 445.24,711.34 437.98,710.74"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="5.57" length="9.38" shape="440.94,701.61 443.78,702.15 445.48,701.57 446.07,699.86 445.53,697.03"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.11" length="30.30" shape="439.95,704.66 447.82,706.13 454.90,705.17 461.19,701.79 466.69,695.97"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="13.89" length="13.72" shape="439.95,704.66 450.62,708.51 452.77,709.53"/>
        <lane id=":C2_14_1" index="1" speed="13.89" length="4.38" shape="438.97,707.70 443.09,709.17"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="13.89" length="17.14" shape="452.77,709.53 458.56,712.27 463.78,715.93 466.28,719.50"/>
        <lane id=":C2_19_1" index="1" speed="13.89" length="23.53" shape="443.09,709.17 448.92,711.24 456.28,714.55 461.06,717.63 463.24,720.49"/>
    </edge>
    <edge id=":C2B2.90.00_0" function="internal">
        <lane id=":C2B2.90.00_0_0" index="0" speed="13.89" length="8.27" shape="425.04,633.98 422.57,626.37"/>
        <lane id=":C2B2.90.00_0_1" index="1" speed="13.89" length="8.27" shape="428.08,632.99 425.61,625.38"/>
        <lane id=":C2B2.90.00_0_2" index="2" speed="13.89" length="8.27" shape="428.08,632.99 427.80,630.49 428.37,628.69 428.94,626.89 428.65,624.39"/>
    </edge>
    <edge id=":C2C1.292.67_0" function="internal">
        <lane id=":C2C1.292.67_0_0" index="0" speed="13.89" length="8.27" shape="622.21,476.48 626.91,470.01"/>
        <lane id=":C2C1.292.67_0_1" index="1" speed="13.89" length="8.27" shape="624.79,478.37 629.50,471.89"/>
        <lane id=":C2C1.292.67_0_2" index="2" speed="13.89" length="8.27" shape="624.79,478.37 626.65,476.67 628.44,476.07 630.23,475.47 632.09,473.77"/>
    </edge>
    <edge id=":C2C3.292.67_0" function="internal">
        <lane id=":C2C3.292.67_0_0" index="0" speed="13.89" length="8.27" shape="181.18,630.67 173.57,628.19"/>
        <lane id=":C2C3.292.67_0_1" index="1" speed="13.89" length="8.27" shape="182.17,627.63 174.56,625.15"/>
        <lane id=":C2C3.292.67_0_2" index="2" speed="13.89" length="8.27" shape="182.17,627.63 179.98,626.39 178.86,624.87 177.74,623.34 175.55,622.11"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="12.91" length="20.08" shape="139.05,616.98 131.97,614.93 126.35,613.87 122.20,613.81 119.52,614.73"/>
        <lane id=":C3_0_1" index="1" speed="13.80" length="23.04" shape="140.04,613.93 132.20,611.73 125.85,610.69 120.99,610.83 117.64,612.14"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="13.89" length="38.40" shape="140.04,613.93 130.88,609.58 124.33,603.32 120.40,595.16 119.09,585.10"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="8.99" length="7.79" shape="141.03,610.89 134.35,607.17 134.28,607.05"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="8.99" length="19.13" shape="134.28,607.05 131.07,601.97 131.60,596.16 136.35,590.63"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="5.57" length="9.38" shape="141.99,598.40 139.89,600.37 139.36,602.10 140.40,603.57 143.01,604.80"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="13.89" length="27.78" shape="141.99,598.40 119.52,614.73"/>
        <lane id=":C3_5_1" index="1" speed="13.89" length="27.78" shape="140.11,595.81 117.64,612.14"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="8.99" length="3.72" shape="138.23,593.22 134.86,594.79"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="8.99" length="23.20" shape="134.86,594.79 131.30,596.44 125.16,596.04 120.77,592.20 119.09,585.10"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="5.57" length="9.38" shape="128.69,585.10 129.05,587.97 130.14,589.41 131.94,589.44 134.47,588.04"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="13.11" length="30.30" shape="125.49,585.10 126.52,593.04 129.62,599.47 134.79,604.41 142.02,607.85"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="13.89" length="13.72" shape="125.49,585.10 125.12,596.44 124.81,598.80"/>
        <lane id=":C3_10_1" index="1" speed="13.89" length="4.38" shape="122.29,585.10 122.17,589.48"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="13.89" length="17.14" shape="124.81,598.80 124.00,605.15 122.13,611.25 119.52,614.73"/>
        <lane id=":C3_18_1" index="1" speed="13.89" length="23.53" shape="122.17,589.48 122.00,595.66 121.13,603.69 119.67,609.18 117.64,612.14"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="12.91" length="20.07" shape="111.99,604.37 113.70,602.11 114.92,598.14 115.65,592.47 115.89,585.10"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="13.89" length="27.78" shape="111.99,604.37 134.47,588.04"/>
        <lane id=":C3_13_1" index="1" speed="13.89" length="27.78" shape="113.88,606.96 136.35,590.63"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="13.89" length="4.82" shape="115.76,609.55 120.03,607.32"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="13.89" length="22.47" shape="120.03,607.32 121.05,606.79 127.19,605.59 134.18,605.94 142.02,607.85"/>
    </edge>
    <edge id=":C3B3.90.00_0" function="internal">
        <lane id=":C3B3.90.00_0_0" index="0" speed="13.89" length="8.27" shape="188.10,549.08 194.57,544.38"/>
        <lane id=":C3B3.90.00_0_1" index="1" speed="13.89" length="8.27" shape="189.98,551.67 196.46,546.97"/>
        <lane id=":C3B3.90.00_0_2" index="2" speed="13.89" length="8.27" shape="189.98,551.67 192.27,550.62 194.16,550.61 196.05,550.60 198.34,549.55"/>
    </edge>
    <edge id=":C3C2.292.67_0" function="internal">
        <lane id=":C3C2.292.67_0_0" index="0" speed="13.89" length="8.27" shape="398.81,687.92 406.42,690.40"/>
        <lane id=":C3C2.292.67_0_1" index="1" speed="13.89" length="8.27" shape="397.83,690.96 405.43,693.44"/>
        <lane id=":C3C2.292.67_0_2" index="2" speed="13.89" length="8.27" shape="397.83,690.96 400.01,692.20 401.13,693.72 402.26,695.25 404.44,696.48"/>
    </edge>
    <edge id=":C3C4.292.67_0" function="internal">
        <lane id=":C3C4.292.67_0_0" index="0" speed="13.89" length="8.27" shape="115.89,316.13 115.89,308.13"/>
        <lane id=":C3C4.292.67_0_1" index="1" speed="13.89" length="8.27" shape="119.09,316.13 119.09,308.13"/>
        <lane id=":C3C4.292.67_0_2" index="2" speed="13.89" length="8.27" shape="119.09,316.13 119.59,313.67 120.69,312.13 121.79,310.59 122.29,308.13"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="12.91" length="20.08" shape="115.89,271.84 115.65,264.47 114.92,258.80 113.70,254.83 111.99,252.56"/>
        <lane id=":C4_0_1" index="1" speed="13.80" length="23.04" shape="119.09,271.84 118.76,263.69 117.79,257.34 116.16,252.76 113.87,249.98"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="13.89" length="38.40" shape="119.09,271.84 120.40,261.77 124.33,253.61 130.87,247.36 140.04,243.00"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="8.99" length="7.79" shape="122.29,271.84 123.76,264.34 123.85,264.23"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="8.99" length="19.14" shape="123.85,264.23 127.70,259.60 133.38,258.31 140.11,261.13"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="5.57" length="9.38" shape="134.47,268.89 131.94,267.50 130.13,267.53 129.05,268.98 128.69,271.84"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="13.89" length="27.78" shape="134.47,268.89 111.99,252.56"/>
        <lane id=":C4_5_1" index="1" speed="13.89" length="27.78" shape="136.35,266.30 113.87,249.98"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="8.99" length="3.73" shape="138.23,263.72 135.69,260.98"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="8.99" length="23.19" shape="135.69,260.98 133.02,258.12 131.51,252.15 133.80,246.79 140.04,243.00"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="5.57" length="9.38" shape="143.00,252.13 140.39,253.36 139.35,254.84 139.89,256.56 141.99,258.54"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="13.11" length="30.30" shape="142.01,249.09 134.78,252.52 129.62,257.46 126.52,263.90 125.49,271.84"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="13.89" length="13.72" shape="142.01,249.09 131.12,252.24 128.78,252.68"/>
        <lane id=":C4_10_1" index="1" speed="13.89" length="4.38" shape="141.03,246.05 136.83,247.28"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" speed="13.89" length="17.14" shape="128.78,252.68 122.48,253.86 116.11,253.97 111.99,252.56"/>
        <lane id=":C4_18_1" index="1" speed="13.89" length="23.53" shape="136.83,247.28 130.89,249.03 122.99,250.68 117.32,251.00 113.87,249.98"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="12.91" length="20.07" shape="119.52,242.21 122.20,243.13 126.35,243.06 131.96,242.00 139.05,239.96"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="13.89" length="27.78" shape="119.52,242.21 141.99,258.54"/>
        <lane id=":C4_13_1" index="1" speed="13.89" length="27.78" shape="117.64,244.80 140.11,261.13"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="13.89" length="4.82" shape="115.75,247.39 119.20,250.76"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" speed="13.89" length="22.47" shape="119.20,250.76 120.01,251.57 123.06,257.04 124.88,263.79 125.49,271.84"/>
    </edge>
    <edge id=":C4B4.90.00_0" function="internal">
        <lane id=":C4B4.90.00_0_0" index="0" speed="13.89" length="8.27" shape="195.63,297.51 202.10,302.21"/>
        <lane id=":C4B4.90.00_0_1" index="1" speed="13.89" length="8.27" shape="193.74,300.09 200.22,304.80"/>
        <lane id=":C4B4.90.00_0_2" index="2" speed="13.89" length="8.27" shape="193.74,300.09 195.44,301.95 196.04,303.74 196.64,305.53 198.34,307.39"/>
    </edge>
    <edge id=":C4C3.292.67_0" function="internal">
        <lane id=":C4C3.292.67_0_0" index="0" speed="13.89" length="8.27" shape="128.69,540.81 128.69,548.81"/>
        <lane id=":C4C3.292.67_0_1" index="1" speed="13.89" length="8.27" shape="125.49,540.81 125.49,548.81"/>
        <lane id=":C4C3.292.67_0_2" index="2" speed="13.89" length="8.27" shape="125.49,540.81 124.99,543.27 123.89,544.81 122.79,546.35 122.29,548.81"/>
    </edge>
    <edge id=":C4C5.292.67_0" function="internal">
        <lane id=":C4C5.292.67_0_0" index="0" speed="13.89" length="8.27" shape="394.86,156.84 402.47,154.37"/>
        <lane id=":C4C5.292.67_0_1" index="1" speed="13.89" length="8.27" shape="395.85,159.89 403.46,157.42"/>
        <lane id=":C4C5.292.67_0_2" index="2" speed="13.89" length="8.27" shape="395.85,159.89 398.34,159.60 400.15,160.17 401.95,160.75 404.44,160.46"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="5.57" length="9.38" shape="464.10,162.85 462.13,160.74 460.40,160.21 458.93,161.25 457.70,163.86"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="13.11" length="30.30" shape="466.69,160.97 461.19,155.15 454.90,151.77 447.82,150.81 439.95,152.28"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" speed="13.89" length="13.72" shape="466.69,160.97 460.33,151.58 459.19,149.49"/>
        <lane id=":C5_2_1" index="1" speed="13.89" length="4.39" shape="469.28,159.09 466.80,155.47"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" speed="13.89" length="17.13" shape="459.19,149.49 456.12,143.87 454.04,137.84 454.11,133.49"/>
        <lane id=":C5_16_1" index="1" speed="13.89" length="23.52" shape="466.80,155.47 463.31,150.37 459.30,143.36 457.25,138.07 457.16,134.48"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="12.91" length="20.07" shape="466.29,137.44 466.24,140.28 467.59,144.20 470.33,149.22 474.46,155.32"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="13.89" length="27.78" shape="466.29,137.44 457.70,163.86"/>
        <lane id=":C5_5_1" index="1" speed="13.89" length="27.78" shape="463.24,136.46 454.66,162.88"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="13.89" length="4.82" shape="460.20,135.47 458.05,139.79"/>
    </edge>
    <edge id=":C5_17" function="internal">
        <lane id=":C5_17_0" index="0" speed="13.89" length="22.47" shape="458.05,139.79 457.54,140.81 453.28,145.39 447.42,149.22 439.95,152.28"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="12.91" length="20.08" shape="436.99,143.15 443.92,140.64 449.09,138.20 452.48,135.81 454.11,133.49"/>
        <lane id=":C5_8_1" index="1" speed="13.81" length="23.04" shape="437.98,146.20 445.62,143.37 451.36,140.47 455.21,137.51 457.16,134.48"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" speed="13.89" length="38.40" shape="437.98,146.20 447.95,144.33 456.92,145.54 464.90,149.83 471.87,157.20"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="8.99" length="7.78" shape="438.96,149.24 446.55,148.32 446.68,148.37"/>
    </edge>
    <edge id=":C5_18" function="internal">
        <lane id=":C5_18_0" index="0" speed="8.99" length="19.14" shape="446.68,148.37 452.27,150.60 455.25,155.61 454.66,162.88"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" speed="5.57" length="9.38" shape="445.53,159.91 446.07,157.08 445.48,155.37 443.77,154.78 440.94,155.32"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="13.89" length="27.78" shape="445.53,159.91 454.11,133.49"/>
        <lane id=":C5_13_1" index="1" speed="13.89" length="27.78" shape="448.57,160.90 457.16,134.48"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" speed="8.99" length="3.73" shape="451.61,161.89 453.43,158.63"/>
    </edge>
    <edge id=":C5_19" function="internal">
        <lane id=":C5_19_0" index="0" speed="8.99" length="23.20" shape="453.43,158.63 455.33,155.21 460.53,151.92 466.34,152.45 471.87,157.20"/>
    </edge>
    <edge id=":C5B5.90.00_0" function="internal">
        <lane id=":C5B5.90.00_0_0" index="0" speed="13.89" length="8.27" shape="437.21,226.92 434.74,234.53"/>
        <lane id=":C5B5.90.00_0_1" index="1" speed="13.89" length="8.27" shape="434.17,225.93 431.70,233.54"/>
        <lane id=":C5B5.90.00_0_2" index="2" speed="13.89" length="8.27" shape="434.17,225.93 432.93,228.12 431.41,229.24 429.89,230.36 428.66,232.55"/>
    </edge>
    <edge id=":C5C1.292.67_0" function="internal">
        <lane id=":C5C1.292.67_0_0" index="0" speed="13.89" length="8.27" shape="632.56,372.93 637.26,379.40"/>
        <lane id=":C5C1.292.67_0_1" index="1" speed="13.89" length="8.27" shape="629.97,374.81 634.67,381.29"/>
        <lane id=":C5C1.292.67_0_2" index="2" speed="13.89" length="8.27" shape="629.97,374.81 631.02,377.10 631.03,378.99 631.04,380.88 632.09,383.17"/>
    </edge>
    <edge id=":C5C4.292.67_0" function="internal">
        <lane id=":C5C4.292.67_0_0" index="0" speed="13.89" length="8.27" shape="185.14,238.44 177.53,240.91"/>
        <lane id=":C5C4.292.67_0_1" index="1" speed="13.89" length="8.27" shape="184.15,235.40 176.54,237.87"/>
        <lane id=":C5C4.292.67_0_2" index="2" speed="13.89" length="8.27" shape="184.15,235.40 181.65,235.68 179.85,235.11 178.05,234.54 175.55,234.83"/>
    </edge>
    <edge id=":D1C1.90.00_0" function="internal">
        <lane id=":D1C1.90.00_0_0" index="0" speed="13.89" length="8.27" shape="729.00,434.87 721.00,434.87"/>
        <lane id=":D1C1.90.00_0_1" index="1" speed="13.89" length="8.27" shape="729.00,431.67 721.00,431.67"/>
        <lane id=":D1C1.90.00_0_2" index="2" speed="13.89" length="8.27" shape="729.00,431.67 726.54,431.17 725.00,430.07 723.46,428.97 721.00,428.47"/>
    </edge>
    <edge id=":D2C2.90.00_0" function="internal">
        <lane id=":D2C2.90.00_0_0" index="0" speed="13.89" length="8.27" shape="471.39,776.63 468.92,769.02"/>
        <lane id=":D2C2.90.00_0_1" index="1" speed="13.89" length="8.27" shape="474.44,775.64 471.97,768.03"/>
        <lane id=":D2C2.90.00_0_2" index="2" speed="13.89" length="8.27" shape="474.44,775.64 474.15,773.15 474.72,771.34 475.30,769.54 475.01,767.05"/>
    </edge>
    <edge id=":D3C3.90.00_0" function="internal">
        <lane id=":D3C3.90.00_0_0" index="0" speed="13.89" length="8.27" shape="66.75,637.25 73.22,632.55"/>
        <lane id=":D3C3.90.00_0_1" index="1" speed="13.89" length="8.27" shape="68.63,639.84 75.11,635.14"/>
        <lane id=":D3C3.90.00_0_2" index="2" speed="13.89" length="8.27" shape="68.63,639.84 70.92,638.79 72.81,638.78 74.70,638.77 76.99,637.72"/>
    </edge>
    <edge id=":D4C4.90.00_0" function="internal">
        <lane id=":D4C4.90.00_0_0" index="0" speed="13.89" length="8.27" shape="74.28,209.34 80.75,214.04"/>
        <lane id=":D4C4.90.00_0_1" index="1" speed="13.89" length="8.27" shape="72.40,211.92 78.87,216.63"/>
        <lane id=":D4C4.90.00_0_2" index="2" speed="13.89" length="8.27" shape="72.40,211.92 74.09,213.78 74.69,215.57 75.29,217.36 76.99,219.22"/>
    </edge>
    <edge id=":D5C5.90.00_0" function="internal">
        <lane id=":D5C5.90.00_0_0" index="0" speed="13.89" length="8.27" shape="483.57,84.26 481.09,91.87"/>
        <lane id=":D5C5.90.00_0_1" index="1" speed="13.89" length="8.27" shape="480.53,83.28 478.05,90.88"/>
        <lane id=":D5C5.90.00_0_2" index="2" speed="13.89" length="8.27" shape="480.53,83.28 479.29,85.46 477.77,86.58 476.24,87.71 475.01,89.89"/>
    </edge>

    <edge id="A1B1" from="A1" to="A1B1.90.00" priority="-1" shape="365.00,426.87 455.00,426.87">
        <lane id="A1B1_0" index="0" speed="13.89" length="70.99" shape="380.01,422.07 451.00,422.07"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="70.99" shape="380.01,425.27 451.00,425.27"/>
    </edge>
    <edge id="A1B1.90.00" from="A1B1.90.00" to="B1" priority="-1" shape="455.00,430.07 515.00,430.07">
        <lane id="A1B1.90.00_0" index="0" speed="13.89" length="36.29" shape="459.00,422.07 495.29,422.07"/>
        <lane id="A1B1.90.00_1" index="1" speed="13.89" length="36.29" shape="459.00,425.27 495.29,425.27"/>
        <lane id="A1B1.90.00_2" index="2" speed="13.89" length="36.29" shape="459.00,428.47 495.29,428.47"/>
    </edge>
    <edge id="A1B2" from="A1" to="A1B2.90.00" priority="-1" shape="366.52,427.98 394.33,513.57">
        <lane id="A1B2_0" index="0" speed="13.89" length="70.99" shape="375.72,440.77 397.66,508.28"/>
        <lane id="A1B2_1" index="1" speed="13.89" length="70.99" shape="372.68,441.76 394.62,509.27"/>
    </edge>
    <edge id="A1B2.90.00" from="A1B2.90.00" to="B2" priority="-1" shape="391.29,514.56 409.83,571.62">
        <lane id="A1B2.90.00_0" index="0" speed="13.89" length="36.30" shape="400.13,515.89 411.35,550.41"/>
        <lane id="A1B2.90.00_1" index="1" speed="13.89" length="36.30" shape="397.09,516.88 408.31,551.40"/>
        <lane id="A1B2.90.00_2" index="2" speed="13.89" length="36.30" shape="394.05,517.87 405.26,552.39"/>
    </edge>
    <edge id="A1B3" from="A1" to="A1B3.90.00" priority="-1" shape="365.94,429.76 293.13,482.66">
        <lane id="A1B3_0" index="0" speed="13.89" length="70.99" shape="356.61,442.47 299.19,484.19"/>
        <lane id="A1B3_1" index="1" speed="13.89" length="70.99" shape="354.73,439.88 297.30,481.60"/>
    </edge>
    <edge id="A1B3.90.00" from="A1B3.90.00" to="B3" priority="-1" shape="291.25,480.08 242.71,515.34">
        <lane id="A1B3.90.00_0" index="0" speed="13.89" length="36.30" shape="292.72,488.90 263.35,510.23"/>
        <lane id="A1B3.90.00_1" index="1" speed="13.89" length="36.30" shape="290.84,486.31 261.47,507.65"/>
        <lane id="A1B3.90.00_2" index="2" speed="13.89" length="36.30" shape="288.96,483.72 259.59,505.06"/>
    </edge>
    <edge id="A1B4" from="A1" to="A1B4.90.00" priority="-1" shape="364.06,429.76 291.25,376.86">
        <lane id="A1B4_0" index="0" speed="13.89" length="70.99" shape="349.09,424.82 291.66,383.09"/>
        <lane id="A1B4_1" index="1" speed="13.89" length="70.99" shape="350.98,422.23 293.55,380.51"/>
    </edge>
    <edge id="A1B4.90.00" from="A1B4.90.00" to="B4" priority="-1" shape="293.13,374.27 244.59,339.01">
        <lane id="A1B4.90.00_0" index="0" speed="13.89" length="36.30" shape="285.19,378.39 255.83,357.06"/>
        <lane id="A1B4.90.00_1" index="1" speed="13.89" length="36.30" shape="287.07,375.80 257.71,354.47"/>
        <lane id="A1B4.90.00_2" index="2" speed="13.89" length="36.30" shape="288.95,373.21 259.59,351.88"/>
    </edge>
    <edge id="A1B5" from="A1" to="A1B5.90.00" priority="-1" shape="363.48,427.98 391.29,342.38">
        <lane id="A1B5_0" index="0" speed="13.89" length="70.99" shape="363.55,412.21 385.49,344.70"/>
        <lane id="A1B5_1" index="1" speed="13.89" length="70.99" shape="366.60,413.20 388.53,345.69"/>
    </edge>
    <edge id="A1B5.90.00" from="A1B5.90.00" to="B5" priority="-1" shape="394.33,343.37 412.87,286.31">
        <lane id="A1B5.90.00_0" index="0" speed="13.89" length="36.30" shape="387.96,337.09 399.18,302.57"/>
        <lane id="A1B5.90.00_1" index="1" speed="13.89" length="36.30" shape="391.00,338.08 402.22,303.56"/>
        <lane id="A1B5.90.00_2" index="2" speed="13.89" length="36.30" shape="394.04,339.07 405.26,304.55"/>
    </edge>
    <edge id="B1A1" from="B1" to="B1A1.90.00" priority="-1" shape="515.00,430.07 425.00,430.07">
        <lane id="B1A1_0" index="0" speed="13.89" length="66.29" shape="495.29,434.87 429.00,434.87"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="66.29" shape="495.29,431.67 429.00,431.67"/>
    </edge>
    <edge id="B1A1.90.00" from="B1A1.90.00" to="A1" priority="-1" shape="425.00,426.87 365.00,426.87">
        <lane id="B1A1.90.00_0" index="0" speed="13.89" length="40.99" shape="421.00,434.87 380.01,434.87"/>
        <lane id="B1A1.90.00_1" index="1" speed="13.89" length="40.99" shape="421.00,431.67 380.01,431.67"/>
        <lane id="B1A1.90.00_2" index="2" speed="13.89" length="40.99" shape="421.00,428.47 380.01,428.47"/>
    </edge>
    <edge id="B1B2" from="B1" to="B1B2.116.34" priority="-1" shape="516.29,429.41 447.91,523.53">
        <lane id="B1B2_0" index="0" speed="13.89" length="92.64" shape="508.59,448.17 454.14,523.12"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="92.64" shape="506.01,446.29 451.56,521.23"/>
    </edge>
    <edge id="B1B2.116.34" from="B1B2.116.34" to="B2" priority="-1" shape="445.32,521.65 410.06,570.19">
        <lane id="B1B2.116.34_0" index="0" speed="13.89" length="36.30" shape="449.44,529.59 428.11,558.95"/>
        <lane id="B1B2.116.34_1" index="1" speed="13.89" length="36.30" shape="446.85,527.71 425.52,557.07"/>
        <lane id="B1B2.116.34_2" index="2" speed="13.89" length="36.30" shape="444.26,525.83 422.93,555.19"/>
    </edge>
    <edge id="B1B5" from="B1" to="B1B5.116.34" priority="-1" shape="513.70,429.41 445.32,335.29">
        <lane id="B1B5_0" index="0" speed="13.89" length="92.64" shape="498.24,416.29 443.79,341.35"/>
        <lane id="B1B5_1" index="1" speed="13.89" length="92.64" shape="500.83,414.41 446.38,339.47"/>
    </edge>
    <edge id="B1B5.116.34" from="B1B5.116.34" to="B5" priority="-1" shape="447.91,333.41 412.65,284.87">
        <lane id="B1B5.116.34_0" index="0" speed="13.89" length="36.30" shape="439.09,334.88 417.75,305.51"/>
        <lane id="B1B5.116.34_1" index="1" speed="13.89" length="36.30" shape="441.68,332.99 420.34,303.63"/>
        <lane id="B1B5.116.34_2" index="2" speed="13.89" length="36.30" shape="444.26,331.11 422.93,301.75"/>
    </edge>
    <edge id="B1C1" from="B1" to="B1C1.90.00" priority="-1" shape="515.00,426.87 605.00,426.87">
        <lane id="B1C1_0" index="0" speed="13.89" length="77.93" shape="523.07,422.07 601.00,422.07"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="77.93" shape="523.07,425.27 601.00,425.27"/>
    </edge>
    <edge id="B1C1.90.00" from="B1C1.90.00" to="C1" priority="-1" shape="605.00,430.07 665.00,430.07">
        <lane id="B1C1.90.00_0" index="0" speed="13.89" length="36.29" shape="609.00,422.07 645.29,422.07"/>
        <lane id="B1C1.90.00_1" index="1" speed="13.89" length="36.29" shape="609.00,425.27 645.29,425.27"/>
        <lane id="B1C1.90.00_2" index="2" speed="13.89" length="36.29" shape="609.00,428.47 645.29,428.47"/>
    </edge>
    <edge id="B2A1" from="B2" to="B2A1.90.00" priority="-1" shape="409.83,571.62 382.02,486.03">
        <lane id="B2A1_0" index="0" speed="13.89" length="66.30" shape="399.18,554.37 378.69,491.32"/>
        <lane id="B2A1_1" index="1" speed="13.89" length="66.30" shape="402.22,553.38 381.73,490.33"/>
    </edge>
    <edge id="B2A1.90.00" from="B2A1.90.00" to="A1" priority="-1" shape="385.06,485.04 366.52,427.98">
        <lane id="B2A1.90.00_0" index="0" speed="13.89" length="40.99" shape="376.22,483.71 363.55,444.72"/>
        <lane id="B2A1.90.00_1" index="1" speed="13.89" length="40.99" shape="379.26,482.72 366.59,443.74"/>
        <lane id="B2A1.90.00_2" index="2" speed="13.89" length="40.99" shape="382.30,481.73 369.64,442.75"/>
    </edge>
    <edge id="B2B1" from="B2" to="B2B1.116.34" priority="-1" shape="410.06,570.19 478.44,476.07">
        <lane id="B2B1_0" index="0" speed="13.89" length="92.64" shape="417.76,551.43 472.21,476.48"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="92.64" shape="420.34,553.31 474.79,478.37"/>
    </edge>
    <edge id="B2B1.116.34" from="B2B1.116.34" to="B1" priority="-1" shape="481.03,477.95 516.29,429.41">
        <lane id="B2B1.116.34_0" index="0" speed="13.89" length="36.30" shape="476.91,470.01 498.24,440.65"/>
        <lane id="B2B1.116.34_1" index="1" speed="13.89" length="36.30" shape="479.50,471.89 500.83,442.53"/>
        <lane id="B2B1.116.34_2" index="2" speed="13.89" length="36.30" shape="482.09,473.77 503.42,444.41"/>
    </edge>
    <edge id="B2B3" from="B2" to="B2B3.116.34" priority="-1" shape="410.86,572.65 300.21,536.70">
        <lane id="B2B3_0" index="0" speed="13.89" length="92.64" shape="390.64,571.13 302.53,542.50"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="92.64" shape="391.63,568.08 303.52,539.46"/>
    </edge>
    <edge id="B2B3.116.34" from="B2B3.116.34" to="B3" priority="-1" shape="301.20,533.66 244.14,515.12">
        <lane id="B2B3.116.34_0" index="0" speed="13.89" length="36.30" shape="294.92,540.03 260.40,528.82"/>
        <lane id="B2B3.116.34_1" index="1" speed="13.89" length="36.30" shape="295.91,536.99 261.39,525.77"/>
        <lane id="B2B3.116.34_2" index="2" speed="13.89" length="36.30" shape="296.90,533.95 262.38,522.73"/>
    </edge>
    <edge id="B2C2" from="B2" to="B2C2.90.00" priority="-1" shape="412.87,570.63 440.68,656.23">
        <lane id="B2C2_0" index="0" speed="13.89" length="77.92" shape="419.93,576.84 444.01,650.94"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="77.92" shape="416.89,577.83 440.97,651.93"/>
    </edge>
    <edge id="B2C2.90.00" from="B2C2.90.00" to="C2" priority="-1" shape="437.64,657.22 456.18,714.28">
        <lane id="B2C2.90.00_0" index="0" speed="13.89" length="36.30" shape="446.48,658.55 457.70,693.07"/>
        <lane id="B2C2.90.00_1" index="1" speed="13.89" length="36.30" shape="443.44,659.54 454.66,694.06"/>
        <lane id="B2C2.90.00_2" index="2" speed="13.89" length="36.30" shape="440.40,660.53 451.61,695.05"/>
    </edge>
    <edge id="B3A1" from="B3" to="B3A1.90.00" priority="-1" shape="242.71,515.34 315.52,462.44">
        <lane id="B3A1_0" index="0" speed="13.89" length="66.30" shape="255.83,499.88 309.46,460.91"/>
        <lane id="B3A1_1" index="1" speed="13.89" length="66.30" shape="257.71,502.47 311.34,463.50"/>
    </edge>
    <edge id="B3A1.90.00" from="B3A1.90.00" to="A1" priority="-1" shape="317.40,465.03 365.94,429.76">
        <lane id="B3A1.90.00_0" index="0" speed="13.89" length="40.99" shape="315.93,456.21 349.09,432.11"/>
        <lane id="B3A1.90.00_1" index="1" speed="13.89" length="40.99" shape="317.82,458.80 350.97,434.70"/>
        <lane id="B3A1.90.00_2" index="2" speed="13.89" length="40.99" shape="319.70,461.38 352.85,437.29"/>
    </edge>
    <edge id="B3B2" from="B3" to="B3B2.116.34" priority="-1" shape="244.14,515.12 354.78,551.07">
        <lane id="B3B2_0" index="0" speed="13.89" length="92.63" shape="264.36,516.64 352.46,545.27"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="92.63" shape="263.37,519.69 351.47,548.31"/>
    </edge>
    <edge id="B3B2.116.34" from="B3B2.116.34" to="B2" priority="-1" shape="353.79,554.11 410.86,572.65">
        <lane id="B3B2.116.34_0" index="0" speed="13.89" length="36.30" shape="360.07,547.74 394.59,558.95"/>
        <lane id="B3B2.116.34_1" index="1" speed="13.89" length="36.30" shape="359.08,550.78 393.60,562.00"/>
        <lane id="B3B2.116.34_2" index="2" speed="13.89" length="36.30" shape="358.09,553.82 392.62,565.04"/>
    </edge>
    <edge id="B3B4" from="B3" to="B3B4.116.34" priority="-1" shape="242.05,516.64 242.05,400.30">
        <lane id="B3B4_0" index="0" speed="13.89" length="92.63" shape="237.25,496.93 237.25,404.30"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="92.63" shape="240.45,496.93 240.45,404.30"/>
    </edge>
    <edge id="B3B4.116.34" from="B3B4.116.34" to="B4" priority="-1" shape="245.25,400.30 245.25,340.30">
        <lane id="B3B4.116.34_0" index="0" speed="13.89" length="36.30" shape="237.25,396.30 237.25,360.00"/>
        <lane id="B3B4.116.34_1" index="1" speed="13.89" length="36.30" shape="240.45,396.30 240.45,360.00"/>
        <lane id="B3B4.116.34_2" index="2" speed="13.89" length="36.30" shape="243.65,396.30 243.65,360.00"/>
    </edge>
    <edge id="B3C3" from="B3" to="B3C3.90.00" priority="-1" shape="244.59,517.93 171.77,570.83">
        <lane id="B3C3_0" index="0" speed="13.89" length="77.92" shape="240.87,526.57 177.83,572.36"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="77.92" shape="238.99,523.98 175.95,569.77"/>
    </edge>
    <edge id="B3C3.90.00" from="B3C3.90.00" to="C3" priority="-1" shape="169.89,568.24 121.35,603.51">
        <lane id="B3C3.90.00_0" index="0" speed="13.89" length="36.29" shape="171.36,577.06 141.99,598.40"/>
        <lane id="B3C3.90.00_1" index="1" speed="13.89" length="36.29" shape="169.47,574.48 140.11,595.81"/>
        <lane id="B3C3.90.00_2" index="2" speed="13.89" length="36.29" shape="167.59,571.89 138.23,593.22"/>
    </edge>
    <edge id="B4A1" from="B4" to="B4A1.90.00" priority="-1" shape="244.59,339.01 317.40,391.91">
        <lane id="B4A1_0" index="0" speed="13.89" length="66.30" shape="263.35,346.71 316.99,385.68"/>
        <lane id="B4A1_1" index="1" speed="13.89" length="66.30" shape="261.47,349.30 315.10,388.26"/>
    </edge>
    <edge id="B4A1.90.00" from="B4A1.90.00" to="A1" priority="-1" shape="315.52,394.50 364.06,429.76">
        <lane id="B4A1.90.00_0" index="0" speed="13.89" length="40.98" shape="323.46,390.38 356.62,414.47"/>
        <lane id="B4A1.90.00_1" index="1" speed="13.89" length="40.98" shape="321.58,392.97 354.74,417.05"/>
        <lane id="B4A1.90.00_2" index="2" speed="13.89" length="40.98" shape="319.70,395.56 352.86,419.64"/>
    </edge>
    <edge id="B4B3" from="B4" to="B4B3.116.34" priority="-1" shape="245.25,340.30 245.25,456.64">
        <lane id="B4B3_0" index="0" speed="13.89" length="92.64" shape="250.05,360.00 250.05,452.64"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="92.64" shape="246.85,360.00 246.85,452.64"/>
    </edge>
    <edge id="B4B3.116.34" from="B4B3.116.34" to="B3" priority="-1" shape="242.05,456.64 242.05,516.64">
        <lane id="B4B3.116.34_0" index="0" speed="13.89" length="36.29" shape="250.05,460.64 250.05,496.93"/>
        <lane id="B4B3.116.34_1" index="1" speed="13.89" length="36.29" shape="246.85,460.64 246.85,496.93"/>
        <lane id="B4B3.116.34_2" index="2" speed="13.89" length="36.29" shape="243.65,460.64 243.65,496.93"/>
    </edge>
    <edge id="B4B5" from="B4" to="B4B5.116.34" priority="-1" shape="243.15,338.78 353.79,302.83">
        <lane id="B4B5_0" index="0" speed="13.89" length="92.63" shape="260.40,328.13 348.50,299.50"/>
        <lane id="B4B5_1" index="1" speed="13.89" length="92.63" shape="261.39,331.17 349.49,302.54"/>
    </edge>
    <edge id="B4B5.116.34" from="B4B5.116.34" to="B5" priority="-1" shape="354.78,305.87 411.85,287.33">
        <lane id="B4B5.116.34_0" index="0" speed="13.89" length="36.30" shape="356.11,297.03 390.64,285.81"/>
        <lane id="B4B5.116.34_1" index="1" speed="13.89" length="36.30" shape="357.10,300.07 391.62,288.85"/>
        <lane id="B4B5.116.34_2" index="2" speed="13.89" length="36.30" shape="358.09,303.11 392.61,291.90"/>
    </edge>
    <edge id="B4C4" from="B4" to="B4C4.90.00" priority="-1" shape="242.71,341.60 169.89,288.70">
        <lane id="B4C4_0" index="0" speed="13.89" length="77.92" shape="233.35,340.73 170.30,294.93"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="77.92" shape="235.23,338.14 172.19,292.34"/>
    </edge>
    <edge id="B4C4.90.00" from="B4C4.90.00" to="C4" priority="-1" shape="171.77,286.11 123.23,250.84">
        <lane id="B4C4.90.00_0" index="0" speed="13.89" length="36.30" shape="163.83,290.23 134.47,268.89"/>
        <lane id="B4C4.90.00_1" index="1" speed="13.89" length="36.30" shape="165.71,287.64 136.35,266.30"/>
        <lane id="B4C4.90.00_2" index="2" speed="13.89" length="36.30" shape="167.59,285.05 138.23,263.72"/>
    </edge>
    <edge id="B5A1" from="B5" to="B5A1.90.00" priority="-1" shape="412.87,286.31 385.06,371.90">
        <lane id="B5A1_0" index="0" speed="13.89" length="66.30" shape="411.35,306.52 390.86,369.58"/>
        <lane id="B5A1_1" index="1" speed="13.89" length="66.30" shape="408.31,305.54 387.82,368.59"/>
    </edge>
    <edge id="B5A1.90.00" from="B5A1.90.00" to="A1" priority="-1" shape="382.02,370.91 363.48,427.98">
        <lane id="B5A1.90.00_0" index="0" speed="13.89" length="40.99" shape="388.39,377.19 375.73,416.17"/>
        <lane id="B5A1.90.00_1" index="1" speed="13.89" length="40.99" shape="385.35,376.20 372.68,415.18"/>
        <lane id="B5A1.90.00_2" index="2" speed="13.89" length="40.99" shape="382.31,375.21 369.64,414.19"/>
    </edge>
    <edge id="B5B1" from="B5" to="B5B1.116.34" priority="-1" shape="412.65,284.87 481.03,378.99">
        <lane id="B5B1_0" index="0" speed="13.89" length="92.64" shape="428.11,297.98 482.56,372.93"/>
        <lane id="B5B1_1" index="1" speed="13.89" length="92.64" shape="425.52,299.86 479.97,374.81"/>
    </edge>
    <edge id="B5B1.116.34" from="B5B1.116.34" to="B1" priority="-1" shape="478.44,380.87 513.70,429.41">
        <lane id="B5B1.116.34_0" index="0" speed="13.89" length="36.29" shape="487.26,379.40 508.59,408.77"/>
        <lane id="B5B1.116.34_1" index="1" speed="13.89" length="36.29" shape="484.67,381.29 506.01,410.65"/>
        <lane id="B5B1.116.34_2" index="2" speed="13.89" length="36.29" shape="482.09,383.17 503.42,412.53"/>
    </edge>
    <edge id="B5B4" from="B5" to="B5B4.116.34" priority="-1" shape="411.85,287.33 301.20,323.28">
        <lane id="B5B4_0" index="0" speed="13.89" length="92.64" shape="394.59,297.98 306.49,326.61"/>
        <lane id="B5B4_1" index="1" speed="13.89" length="92.64" shape="393.60,294.94 305.50,323.57"/>
    </edge>
    <edge id="B5B4.116.34" from="B5B4.116.34" to="B4" priority="-1" shape="300.21,320.24 243.15,338.78">
        <lane id="B5B4.116.34_0" index="0" speed="13.89" length="36.30" shape="298.88,329.08 264.36,340.30"/>
        <lane id="B5B4.116.34_1" index="1" speed="13.89" length="36.30" shape="297.89,326.04 263.37,337.26"/>
        <lane id="B5B4.116.34_2" index="2" speed="13.89" length="36.30" shape="296.90,323.00 262.38,334.21"/>
    </edge>
    <edge id="B5C5" from="B5" to="B5C5.90.00" priority="-1" shape="409.83,285.32 437.64,199.72">
        <lane id="B5C5_0" index="0" speed="13.89" length="77.92" shape="407.76,276.15 431.84,202.04"/>
        <lane id="B5C5_1" index="1" speed="13.89" length="77.92" shape="410.81,277.14 434.88,203.03"/>
    </edge>
    <edge id="B5C5.90.00" from="B5C5.90.00" to="C5" priority="-1" shape="440.68,200.71 459.22,143.65">
        <lane id="B5C5.90.00_0" index="0" speed="13.89" length="36.30" shape="434.31,194.43 445.53,159.91"/>
        <lane id="B5C5.90.00_1" index="1" speed="13.89" length="36.30" shape="437.35,195.42 448.57,160.90"/>
        <lane id="B5C5.90.00_2" index="2" speed="13.89" length="36.30" shape="440.39,196.41 451.61,161.89"/>
    </edge>
    <edge id="C1B1" from="C1" to="C1B1.90.00" priority="-1" shape="665.00,430.07 575.00,430.07">
        <lane id="C1B1_0" index="0" speed="13.89" length="66.29" shape="645.29,434.87 579.00,434.87"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="66.29" shape="645.29,431.67 579.00,431.67"/>
    </edge>
    <edge id="C1B1.90.00" from="C1B1.90.00" to="B1" priority="-1" shape="575.00,426.87 515.00,426.87">
        <lane id="C1B1.90.00_0" index="0" speed="13.89" length="47.93" shape="571.00,434.87 523.07,434.87"/>
        <lane id="C1B1.90.00_1" index="1" speed="13.89" length="47.93" shape="571.00,431.67 523.07,431.67"/>
        <lane id="C1B1.90.00_2" index="2" speed="13.89" length="47.93" shape="571.00,428.47 523.07,428.47"/>
    </edge>
    <edge id="C1C2" from="C1" to="C1C2.292.67" priority="-1" shape="666.29,429.41 494.26,666.19">
        <lane id="C1C2_0" index="0" speed="13.89" length="268.97" shape="658.59,448.17 500.50,665.77"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="268.97" shape="656.00,446.29 497.91,663.89"/>
    </edge>
    <edge id="C1C2.292.67" from="C1C2.292.67" to="C2" priority="-1" shape="491.68,664.31 456.41,712.85">
        <lane id="C1C2.292.67_0" index="0" speed="13.89" length="36.30" shape="495.80,672.25 474.46,701.62"/>
        <lane id="C1C2.292.67_1" index="1" speed="13.89" length="36.30" shape="493.21,670.37 471.87,699.73"/>
        <lane id="C1C2.292.67_2" index="2" speed="13.89" length="36.30" shape="490.62,668.49 469.28,697.85"/>
    </edge>
    <edge id="C1C5" from="C1" to="C1C5.292.67" priority="-1" shape="663.70,429.41 491.68,192.63">
        <lane id="C1C5_0" index="0" speed="13.89" length="268.97" shape="648.24,416.29 490.15,198.69"/>
        <lane id="C1C5_1" index="1" speed="13.89" length="268.97" shape="650.83,414.41 492.74,196.80"/>
    </edge>
    <edge id="C1C5.292.67" from="C1C5.292.67" to="C5" priority="-1" shape="494.26,190.75 459.00,142.21">
        <lane id="C1C5.292.67_0" index="0" speed="13.89" length="36.30" shape="485.44,192.22 464.10,162.85"/>
        <lane id="C1C5.292.67_1" index="1" speed="13.89" length="36.30" shape="488.03,190.34 466.69,160.97"/>
        <lane id="C1C5.292.67_2" index="2" speed="13.89" length="36.30" shape="490.62,188.46 469.28,159.09"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1" shape="665.00,426.87 815.00,426.87">
        <lane id="C1D1_0" index="0" speed="13.89" length="141.93" shape="673.07,422.07 815.00,422.07"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="141.93" shape="673.07,425.27 815.00,425.27"/>
    </edge>
    <edge id="C2B2" from="C2" to="C2B2.90.00" priority="-1" shape="456.18,714.28 428.37,628.69">
        <lane id="C2B2_0" index="0" speed="13.89" length="66.30" shape="445.53,697.03 425.04,633.98"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="66.30" shape="448.57,696.04 428.08,632.99"/>
    </edge>
    <edge id="C2B2.90.00" from="C2B2.90.00" to="B2" priority="-1" shape="431.41,627.70 412.87,570.63">
        <lane id="C2B2.90.00_0" index="0" speed="13.89" length="47.92" shape="422.57,626.37 407.76,580.79"/>
        <lane id="C2B2.90.00_1" index="1" speed="13.89" length="47.92" shape="425.61,625.38 410.80,579.80"/>
        <lane id="C2B2.90.00_2" index="2" speed="13.89" length="47.92" shape="428.65,624.39 413.85,578.81"/>
    </edge>
    <edge id="C2C1" from="C2" to="C2C1.292.67" priority="-1" shape="456.41,712.85 628.44,476.07">
        <lane id="C2C1_0" index="0" speed="13.89" length="268.98" shape="464.11,694.09 622.21,476.48"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="268.98" shape="466.69,695.97 624.79,478.37"/>
    </edge>
    <edge id="C2C1.292.67" from="C2C1.292.67" to="C1" priority="-1" shape="631.03,477.95 666.29,429.41">
        <lane id="C2C1.292.67_0" index="0" speed="13.89" length="36.30" shape="626.91,470.01 648.24,440.65"/>
        <lane id="C2C1.292.67_1" index="1" speed="13.89" length="36.30" shape="629.50,471.89 650.83,442.53"/>
        <lane id="C2C1.292.67_2" index="2" speed="13.89" length="36.30" shape="632.09,473.77 653.42,444.41"/>
    </edge>
    <edge id="C2C3" from="C2" to="C2C3.292.67" priority="-1" shape="457.21,715.31 178.86,624.87">
        <lane id="C2C3_0" index="0" speed="13.89" length="268.97" shape="436.99,713.79 181.18,630.67"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="268.97" shape="437.98,710.74 182.17,627.63"/>
    </edge>
    <edge id="C2C3.292.67" from="C2C3.292.67" to="C3" priority="-1" shape="179.85,621.82 122.79,603.28">
        <lane id="C2C3.292.67_0" index="0" speed="13.89" length="36.30" shape="173.57,628.19 139.05,616.98"/>
        <lane id="C2C3.292.67_1" index="1" speed="13.89" length="36.30" shape="174.56,625.15 140.04,613.93"/>
        <lane id="C2C3.292.67_2" index="2" speed="13.89" length="36.30" shape="175.55,622.11 141.03,610.89"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1" shape="459.22,713.29 505.58,855.95">
        <lane id="C2D2_0" index="0" speed="13.89" length="141.92" shape="466.28,719.50 510.15,854.47"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="141.92" shape="463.24,720.49 507.10,855.46"/>
    </edge>
    <edge id="C3B3" from="C3" to="C3B3.90.00" priority="-1" shape="121.35,603.51 194.16,550.61">
        <lane id="C3B3_0" index="0" speed="13.89" length="66.29" shape="134.47,588.04 188.10,549.08"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="66.29" shape="136.35,590.63 189.98,551.67"/>
    </edge>
    <edge id="C3B3.90.00" from="C3B3.90.00" to="B3" priority="-1" shape="196.04,553.20 244.59,517.93">
        <lane id="C3B3.90.00_0" index="0" speed="13.89" length="47.92" shape="194.57,544.38 233.35,516.21"/>
        <lane id="C3B3.90.00_1" index="1" speed="13.89" length="47.92" shape="196.46,546.97 235.23,518.80"/>
        <lane id="C3B3.90.00_2" index="2" speed="13.89" length="47.92" shape="198.34,549.55 237.11,521.39"/>
    </edge>
    <edge id="C3C2" from="C3" to="C3C2.292.67" priority="-1" shape="122.79,603.28 401.13,693.72">
        <lane id="C3C2_0" index="0" speed="13.89" length="268.97" shape="143.01,604.80 398.81,687.92"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="268.97" shape="142.02,607.85 397.83,690.96"/>
    </edge>
    <edge id="C3C2.292.67" from="C3C2.292.67" to="C2" priority="-1" shape="400.15,696.77 457.21,715.31">
        <lane id="C3C2.292.67_0" index="0" speed="13.89" length="36.30" shape="406.42,690.40 440.94,701.61"/>
        <lane id="C3C2.292.67_1" index="1" speed="13.89" length="36.30" shape="405.43,693.44 439.95,704.66"/>
        <lane id="C3C2.292.67_2" index="2" speed="13.89" length="36.30" shape="404.44,696.48 438.97,707.70"/>
    </edge>
    <edge id="C3C4" from="C3" to="C3C4.292.67" priority="-1" shape="120.69,604.81 120.69,312.13">
        <lane id="C3C4_0" index="0" speed="13.89" length="268.97" shape="115.89,585.10 115.89,316.13"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="268.97" shape="119.09,585.10 119.09,316.13"/>
    </edge>
    <edge id="C3C4.292.67" from="C3C4.292.67" to="C4" priority="-1" shape="123.89,312.13 123.89,252.13">
        <lane id="C3C4.292.67_0" index="0" speed="13.89" length="36.29" shape="115.89,308.13 115.89,271.84"/>
        <lane id="C3C4.292.67_1" index="1" speed="13.89" length="36.29" shape="119.09,308.13 119.09,271.84"/>
        <lane id="C3C4.292.67_2" index="2" speed="13.89" length="36.29" shape="122.29,308.13 122.29,271.84"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1" shape="123.23,606.10 1.88,694.27">
        <lane id="C3D3_0" index="0" speed="13.89" length="141.92" shape="119.52,614.73 4.70,698.15"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="141.92" shape="117.64,612.14 2.82,695.56"/>
    </edge>
    <edge id="C4B4" from="C4" to="C4B4.90.00" priority="-1" shape="123.23,250.84 196.04,303.74">
        <lane id="C4B4_0" index="0" speed="13.89" length="66.30" shape="141.99,258.54 195.63,297.51"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="66.30" shape="140.11,261.13 193.74,300.09"/>
    </edge>
    <edge id="C4B4.90.00" from="C4B4.90.00" to="B4" priority="-1" shape="194.16,306.33 242.71,341.60">
        <lane id="C4B4.90.00_0" index="0" speed="13.89" length="47.93" shape="202.10,302.21 240.87,330.38"/>
        <lane id="C4B4.90.00_1" index="1" speed="13.89" length="47.93" shape="200.22,304.80 238.99,332.97"/>
        <lane id="C4B4.90.00_2" index="2" speed="13.89" length="47.93" shape="198.34,307.39 237.11,335.55"/>
    </edge>
    <edge id="C4C3" from="C4" to="C4C3.292.67" priority="-1" shape="123.89,252.13 123.89,544.81">
        <lane id="C4C3_0" index="0" speed="13.89" length="268.97" shape="128.69,271.84 128.69,540.81"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="268.97" shape="125.49,271.84 125.49,540.81"/>
    </edge>
    <edge id="C4C3.292.67" from="C4C3.292.67" to="C3" priority="-1" shape="120.69,544.81 120.69,604.81">
        <lane id="C4C3.292.67_0" index="0" speed="13.89" length="36.29" shape="128.69,548.81 128.69,585.10"/>
        <lane id="C4C3.292.67_1" index="1" speed="13.89" length="36.29" shape="125.49,548.81 125.49,585.10"/>
        <lane id="C4C3.292.67_2" index="2" speed="13.89" length="36.29" shape="122.29,548.81 122.29,585.10"/>
    </edge>
    <edge id="C4C5" from="C4" to="C4C5.292.67" priority="-1" shape="121.80,250.61 400.15,160.17">
        <lane id="C4C5_0" index="0" speed="13.89" length="268.97" shape="139.05,239.96 394.86,156.84"/>
        <lane id="C4C5_1" index="1" speed="13.89" length="268.97" shape="140.04,243.00 395.85,159.89"/>
    </edge>
    <edge id="C4C5.292.67" from="C4C5.292.67" to="C5" priority="-1" shape="401.13,163.22 458.20,144.67">
        <lane id="C4C5.292.67_0" index="0" speed="13.89" length="36.30" shape="402.47,154.37 436.99,143.15"/>
        <lane id="C4C5.292.67_1" index="1" speed="13.89" length="36.30" shape="403.46,157.42 437.98,146.20"/>
        <lane id="C4C5.292.67_2" index="2" speed="13.89" length="36.30" shape="404.44,160.46 438.96,149.24"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1" shape="121.35,253.43 0.00,165.26">
        <lane id="C4D4_0" index="0" speed="13.89" length="141.92" shape="111.99,252.56 -2.82,169.14"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="141.92" shape="113.87,249.98 -0.94,166.55"/>
    </edge>
    <edge id="C5B5" from="C5" to="C5B5.90.00" priority="-1" shape="459.22,143.65 431.41,229.24">
        <lane id="C5B5_0" index="0" speed="13.89" length="66.30" shape="457.70,163.86 437.21,226.92"/>
        <lane id="C5B5_1" index="1" speed="13.89" length="66.30" shape="454.66,162.88 434.17,225.93"/>
    </edge>
    <edge id="C5B5.90.00" from="C5B5.90.00" to="B5" priority="-1" shape="428.37,228.25 409.83,285.32">
        <lane id="C5B5.90.00_0" index="0" speed="13.89" length="47.92" shape="434.74,234.53 419.94,280.10"/>
        <lane id="C5B5.90.00_1" index="1" speed="13.89" length="47.92" shape="431.70,233.54 416.89,279.12"/>
        <lane id="C5B5.90.00_2" index="2" speed="13.89" length="47.92" shape="428.66,232.55 413.85,278.13"/>
    </edge>
    <edge id="C5C1" from="C5" to="C5C1.292.67" priority="-1" shape="459.00,142.21 631.03,378.99">
        <lane id="C5C1_0" index="0" speed="13.89" length="268.98" shape="474.46,155.32 632.56,372.93"/>
        <lane id="C5C1_1" index="1" speed="13.89" length="268.98" shape="471.87,157.20 629.97,374.81"/>
    </edge>
    <edge id="C5C1.292.67" from="C5C1.292.67" to="C1" priority="-1" shape="628.44,380.87 663.70,429.41">
        <lane id="C5C1.292.67_0" index="0" speed="13.89" length="36.29" shape="637.26,379.40 658.59,408.77"/>
        <lane id="C5C1.292.67_1" index="1" speed="13.89" length="36.29" shape="634.67,381.29 656.01,410.65"/>
        <lane id="C5C1.292.67_2" index="2" speed="13.89" length="36.29" shape="632.09,383.17 653.42,412.53"/>
    </edge>
    <edge id="C5C4" from="C5" to="C5C4.292.67" priority="-1" shape="458.20,144.67 179.85,235.11">
        <lane id="C5C4_0" index="0" speed="13.89" length="268.97" shape="440.94,155.32 185.14,238.44"/>
        <lane id="C5C4_1" index="1" speed="13.89" length="268.97" shape="439.95,152.28 184.15,235.40"/>
    </edge>
    <edge id="C5C4.292.67" from="C5C4.292.67" to="C4" priority="-1" shape="178.86,232.07 121.80,250.61">
        <lane id="C5C4.292.67_0" index="0" speed="13.89" length="36.30" shape="177.53,240.91 143.00,252.13"/>
        <lane id="C5C4.292.67_1" index="1" speed="13.89" length="36.30" shape="176.54,237.87 142.01,249.09"/>
        <lane id="C5C4.292.67_2" index="2" speed="13.89" length="36.30" shape="175.55,234.83 141.03,246.05"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1" shape="456.18,142.66 502.53,0.00">
        <lane id="C5D5_0" index="0" speed="13.89" length="141.92" shape="454.11,133.49 497.97,-1.49"/>
        <lane id="C5D5_1" index="1" speed="13.89" length="141.92" shape="457.16,134.48 501.01,-0.50"/>
    </edge>
    <edge id="D1C1" from="D1" to="D1C1.90.00" priority="-1" shape="815.00,430.07 725.00,430.07">
        <lane id="D1C1_0" index="0" speed="13.89" length="86.00" shape="815.00,434.87 729.00,434.87"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="86.00" shape="815.00,431.67 729.00,431.67"/>
    </edge>
    <edge id="D1C1.90.00" from="D1C1.90.00" to="C1" priority="-1" shape="725.00,426.87 665.00,426.87">
        <lane id="D1C1.90.00_0" index="0" speed="13.89" length="47.93" shape="721.00,434.87 673.07,434.87"/>
        <lane id="D1C1.90.00_1" index="1" speed="13.89" length="47.93" shape="721.00,431.67 673.07,431.67"/>
        <lane id="D1C1.90.00_2" index="2" speed="13.89" length="47.93" shape="721.00,428.47 673.07,428.47"/>
    </edge>
    <edge id="D2C2" from="D2" to="D2C2.90.00" priority="-1" shape="502.53,856.94 474.72,771.34">
        <lane id="D2C2_0" index="0" speed="13.89" length="86.01" shape="497.97,858.43 471.39,776.63"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="86.01" shape="501.01,857.44 474.44,775.64"/>
    </edge>
    <edge id="D2C2.90.00" from="D2C2.90.00" to="C2" priority="-1" shape="477.77,770.36 459.22,713.29">
        <lane id="D2C2.90.00_0" index="0" speed="13.89" length="47.92" shape="468.92,769.02 454.11,723.45"/>
        <lane id="D2C2.90.00_1" index="1" speed="13.89" length="47.92" shape="471.97,768.03 457.15,722.46"/>
        <lane id="D2C2.90.00_2" index="2" speed="13.89" length="47.92" shape="475.01,767.05 460.20,721.48"/>
    </edge>
    <edge id="D3C3" from="D3" to="D3C3.90.00" priority="-1" shape="0.00,691.68 72.81,638.78">
        <lane id="D3C3_0" index="0" speed="13.89" length="86.00" shape="-2.82,687.80 66.75,637.25"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="86.00" shape="-0.94,690.39 68.63,639.84"/>
    </edge>
    <edge id="D3C3.90.00" from="D3C3.90.00" to="C3" priority="-1" shape="74.69,641.37 123.23,606.10">
        <lane id="D3C3.90.00_0" index="0" speed="13.89" length="47.92" shape="73.22,632.55 111.99,604.37"/>
        <lane id="D3C3.90.00_1" index="1" speed="13.89" length="47.92" shape="75.11,635.14 113.88,606.96"/>
        <lane id="D3C3.90.00_2" index="2" speed="13.89" length="47.92" shape="76.99,637.72 115.76,609.55"/>
    </edge>
    <edge id="D4C4" from="D4" to="D4C4.90.00" priority="-1" shape="1.88,162.67 74.69,215.57">
        <lane id="D4C4_0" index="0" speed="13.89" length="86.00" shape="4.70,158.79 74.28,209.34"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="86.00" shape="2.82,161.38 72.40,211.92"/>
    </edge>
    <edge id="D4C4.90.00" from="D4C4.90.00" to="C4" priority="-1" shape="72.81,218.16 121.35,253.43">
        <lane id="D4C4.90.00_0" index="0" speed="13.89" length="47.92" shape="80.75,214.04 119.52,242.21"/>
        <lane id="D4C4.90.00_1" index="1" speed="13.89" length="47.92" shape="78.87,216.63 117.64,244.80"/>
        <lane id="D4C4.90.00_2" index="2" speed="13.89" length="47.92" shape="76.99,219.22 115.75,247.39"/>
    </edge>
    <edge id="D5C5" from="D5" to="D5C5.90.00" priority="-1" shape="505.58,0.99 477.77,86.58">
        <lane id="D5C5_0" index="0" speed="13.89" length="86.01" shape="510.15,2.47 483.57,84.26"/>
        <lane id="D5C5_1" index="1" speed="13.89" length="86.01" shape="507.10,1.48 480.53,83.28"/>
    </edge>
    <edge id="D5C5.90.00" from="D5C5.90.00" to="C5" priority="-1" shape="474.72,85.60 456.18,142.66">
        <lane id="D5C5.90.00_0" index="0" speed="13.89" length="47.92" shape="481.09,91.87 466.29,137.44"/>
        <lane id="D5C5.90.00_1" index="1" speed="13.89" length="47.92" shape="478.05,90.88 463.24,136.46"/>
        <lane id="D5C5.90.00_2" index="2" speed="13.89" length="47.92" shape="475.01,89.89 460.20,135.47"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="19" state="rrrrrgggGGgrrrrrrGGGgggrrrrrr"/>
        <phase duration="3"  state="rrrrrgggyygrrrrrryyygggrrrrrr"/>
        <phase duration="6"  state="rrrrrgggrrGrrrrrrrrrGGgrrrrrr"/>
        <phase duration="3"  state="rrrrryyyrryrrrrrrrrryyyrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="19" state="ggGGgrrrrrrGGGgggrrrrrrrrrrrr"/>
        <phase duration="3"  state="ggyygrrrrrryyygggrrrrrrrrrrrr"/>
        <phase duration="6"  state="ggrrGrrrrrrrrrGGgrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyrryrrrrrrrrryyyrrrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="19" state="GrrrrrrrrrrrrrrrrrrrrrrGGGGGG"/>
        <phase duration="3"  state="yrrrrrrrrrrrrrrrrrrrrrryyyyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGgg"/>
        <phase duration="3"  state="rrrryyygrrrryygg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrryrrrrrryy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGgg"/>
        <phase duration="3"  state="rrrryyygrrrryygg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrryrrrrrryy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="31" state="GGGgrrrrGGggrrrr"/>
        <phase duration="3"  state="yyygrrrryyggrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrGGrrrr"/>
        <phase duration="3"  state="rrryrrrrrryyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="31" state="GGGgrrrrGGggrrrr"/>
        <phase duration="3"  state="yyygrrrryyggrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrGGrrrr"/>
        <phase duration="3"  state="rrryrrrrrryyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B5" type="static" programID="0" offset="0">
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="31" state="GGggrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyggrrrryyygrrrr"/>
        <phase duration="6"  state="rrGGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rryyrrrrrrryrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGgg"/>
        <phase duration="3"  state="rrrryyygrrrryygg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrryrrrrrryy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="31" state="rrrrGGGgrrrrGGgg"/>
        <phase duration="3"  state="rrrryyygrrrryygg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrryrrrrrryy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="31" state="GGGgrrrrGGggrrrr"/>
        <phase duration="3"  state="yyygrrrryyggrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrGGrrrr"/>
        <phase duration="3"  state="rrryrrrrrryyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="31" state="GGGgrrrrGGggrrrr"/>
        <phase duration="3"  state="yyygrrrryyggrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrGGrrrr"/>
        <phase duration="3"  state="rrryrrrrrryyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="31" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="31" state="GGggrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyggrrrryyygrrrr"/>
        <phase duration="6"  state="rrGGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rryyrrrrrrryrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="365.00" y="428.47" incLanes="B2A1.90.00_0 B2A1.90.00_1 B2A1.90.00_2 B1A1.90.00_0 B1A1.90.00_1 B1A1.90.00_2 B5A1.90.00_0 B5A1.90.00_1 B5A1.90.00_2 B4A1.90.00_0 B4A1.90.00_1 B4A1.90.00_2 B3A1.90.00_0 B3A1.90.00_1 B3A1.90.00_2" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_2_1 :A1_29_0 :A1_5_0 :A1_6_0 :A1_6_1 :A1_8_0 :A1_8_1 :A1_30_0 :A1_11_0 :A1_12_0 :A1_12_1 :A1_14_0 :A1_14_1 :A1_31_0 :A1_17_0 :A1_18_0 :A1_18_1 :A1_20_0 :A1_20_1 :A1_32_0 :A1_23_0 :A1_24_0 :A1_24_1 :A1_26_0 :A1_26_1 :A1_28_0" shape="362.03,445.22 377.24,440.27 377.00,438.16 377.32,437.42 377.93,436.89 378.82,436.58 380.01,436.47 380.01,420.47 377.93,420.05 377.32,419.52 377.01,418.78 376.98,417.83 377.25,416.66 362.03,411.72 360.99,413.57 360.30,413.99 359.49,414.06 358.58,413.78 357.56,413.17 348.15,426.11 349.59,427.68 349.77,428.47 349.59,429.25 349.05,430.04 348.15,430.82 357.55,443.76 359.49,442.88 360.29,442.95 360.98,443.37 361.56,444.12">
        <request index="0"  response="00000000000001100000011000000" foes="00000000000001100000011000000" cont="0"/>
        <request index="1"  response="11111110000001100001111000000" foes="11111110000001100001111000000" cont="0"/>
        <request index="2"  response="01100001111100000011111000000" foes="11111001111111100011111000000" cont="0"/>
        <request index="3"  response="01100001111100000011111000000" foes="11111001111111100011111000000" cont="0"/>
        <request index="4"  response="11100001111000011011111000000" foes="11100001111000011011111000000" cont="1"/>
        <request index="5"  response="00000001100000000000000000000" foes="00000001100000011000000000000" cont="0"/>
        <request index="6"  response="00000001100000000000000010000" foes="10000011100001111000000011111" cont="0"/>
        <request index="7"  response="00000001100000000000000010000" foes="10000011100001111000000011111" cont="0"/>
        <request index="8"  response="00000000000000000000000010000" foes="01111111100011111000000011110" cont="0"/>
        <request index="9"  response="00000000000010000000000010000" foes="01111111100011111000000011110" cont="0"/>
        <request index="10" response="00000000011010000000000010000" foes="01111000011011111000000011100" cont="1"/>
        <request index="11" response="01100000011000000000000000000" foes="01100000011000000000000000000" cont="0"/>
        <request index="12" response="01100001111000000011111100000" foes="11100001111000000011111110000" cont="0"/>
        <request index="13" response="01100001111000000011111100000" foes="11100001111000000011111110000" cont="0"/>
        <request index="14" response="00000011111000000011111001100" foes="11100011111000000011111001111" cont="0"/>
        <request index="15" response="00000011111000000011111001100" foes="11100011111000000011111001111" cont="0"/>
        <request index="16" response="00011011111000000011100001100" foes="00011011111000000011100001100" cont="1"/>
        <request index="17" response="00000000000000000000000000000" foes="00011000000000000000000001100" cont="0"/>
        <request index="18" response="00000000000010000000000000000" foes="01111000000011111110000011100" cont="0"/>
        <request index="19" response="00000000000010000000000010000" foes="01111000000011111110000011100" cont="0"/>
        <request index="20" response="00000000000010000001100010000" foes="11111000000011111001111111100" cont="0"/>
        <request index="21" response="00000000000010000001100010000" foes="11111000000011111001111111100" cont="0"/>
        <request index="22" response="00000000000010000001111000000" foes="11111000000011100001111000010" cont="1"/>
        <request index="23" response="00000000000000000001100000000" foes="00000000000000000001100000010" cont="0"/>
        <request index="24" response="00000011111110000011100001100" foes="00000011111110000011100001110" cont="0"/>
        <request index="25" response="00000011111110000011100001100" foes="00000011111110000011100001110" cont="0"/>
        <request index="26" response="00000011111001100011100000000" foes="00000011111001111111100011110" cont="0"/>
        <request index="27" response="00000011111001100011100010000" foes="00000011111001111111100011110" cont="0"/>
        <request index="28" response="00000011100001111000011011100" foes="00000011100001111000011011110" cont="0"/>
    </junction>
    <junction id="A1B1.90.00" type="priority" x="455.00" y="428.47" incLanes="A1B1_0 A1B1_1" intLanes=":A1B1.90.00_0_0 :A1B1.90.00_0_1 :A1B1.90.00_0_2" shape="459.00,430.07 459.00,420.47 451.00,420.47 451.00,426.87 454.03,427.70 455.97,429.24 457.21,429.83">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1B2.90.00" type="priority" x="392.81" y="514.06" incLanes="A1B2_0 A1B2_1" intLanes=":A1B2.90.00_0_0 :A1B2.90.00_0_1 :A1B2.90.00_0_2" shape="392.53,518.36 401.66,515.40 399.18,507.79 393.09,509.77 393.24,512.91 392.38,515.22 392.20,516.59">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1B3.90.00" type="priority" x="292.19" y="481.37" incLanes="A1B3_0 A1B3_1" intLanes=":A1B3.90.00_0_0 :A1B3.90.00_0_1 :A1B3.90.00_0_2" shape="300.13,485.49 296.36,480.31 293.43,481.42 290.95,481.32 289.60,481.57 288.02,482.43 293.66,490.20">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1B4.90.00" type="priority" x="292.19" y="375.57" incLanes="A1B4_0 A1B4_1" intLanes=":A1B4.90.00_0_0 :A1B4.90.00_0_1 :A1B4.90.00_0_2" shape="290.72,384.39 294.49,379.21 292.52,376.76 291.86,374.37 291.20,373.16 289.89,371.92 284.25,379.69">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1B5.90.00" type="priority" x="392.81" y="342.87" incLanes="A1B5_0 A1B5_1" intLanes=":A1B5.90.00_0_0 :A1B5.90.00_0_1 :A1B5.90.00_0_2" shape="395.57,339.56 386.44,336.60 383.97,344.21 390.05,346.19 391.78,343.56 393.84,342.19 394.79,341.19">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="515.00" y="428.47" incLanes="C1B1.90.00_0 C1B1.90.00_1 C1B1.90.00_2 B5B1.116.34_0 B5B1.116.34_1 B5B1.116.34_2 A1B1.90.00_0 A1B1.90.00_1 A1B1.90.00_2 B2B1.116.34_0 B2B1.116.34_1 B2B1.116.34_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_4_1 :B1_6_0 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_19_0 :B1_19_1" shape="523.07,436.47 523.07,420.47 519.83,419.07 517.78,417.31 515.43,414.85 512.81,411.69 509.89,407.83 496.94,417.23 497.80,419.03 497.71,419.66 497.26,420.11 496.45,420.38 495.29,420.47 495.29,436.47 497.26,436.83 497.71,437.28 497.81,437.91 497.55,438.72 496.95,439.71 509.89,449.11 512.81,445.25 515.43,442.09 517.78,439.63 519.83,437.87 521.59,436.82">
        <request index="0"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="1"  response="1100000000000000" foes="1111100011000000" cont="0"/>
        <request index="2"  response="1100000010000000" foes="1111100011000000" cont="0"/>
        <request index="3"  response="1100011010000000" foes="1110011011000000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="1100011000000000" cont="0"/>
        <request index="5"  response="0000011000000000" foes="1100011000000000" cont="0"/>
        <request index="6"  response="0000111000001110" foes="1100111000001110" cont="0"/>
        <request index="7"  response="0010111000001110" foes="0010111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="0100000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1100000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1100000010000110" foes="1110000011000110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111000001110" foes="0000111010001110" cont="0"/>
        <request index="14" response="0000111001111110" foes="0000111001111110" cont="1"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="1"/>
    </junction>
    <junction id="B1A1.90.00" type="priority" x="425.00" y="428.47" incLanes="B1A1_0 B1A1_1" intLanes=":B1A1.90.00_0_0 :B1A1.90.00_0_1 :B1A1.90.00_0_2" shape="429.00,436.47 429.00,430.07 425.97,429.24 424.03,427.70 422.79,427.11 421.00,426.87 421.00,436.47">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1B2.116.34" type="priority" x="446.62" y="522.59" incLanes="B1B2_0 B1B2_1" intLanes=":B1B2.116.34_0_0 :B1B2.116.34_0_1 :B1B2.116.34_0_2" shape="455.44,524.06 450.26,520.29 447.81,522.26 445.42,522.92 444.21,523.58 442.97,524.89 450.74,530.53">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1B5.116.34" type="priority" x="446.62" y="334.35" incLanes="B1B5_0 B1B5_1" intLanes=":B1B5.116.34_0_0 :B1B5.116.34_0_1 :B1B5.116.34_0_2" shape="442.49,342.29 447.67,338.53 446.56,335.59 446.67,333.11 446.42,331.76 445.56,330.17 437.79,335.82">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1C1.90.00" type="priority" x="605.00" y="428.47" incLanes="B1C1_0 B1C1_1" intLanes=":B1C1.90.00_0_0 :B1C1.90.00_0_1 :B1C1.90.00_0_2" shape="609.00,430.07 609.00,420.47 601.00,420.47 601.00,426.87 604.03,427.70 605.97,429.24 607.21,429.83">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="411.35" y="571.13" incLanes="C2B2.90.00_0 C2B2.90.00_1 C2B2.90.00_2 B1B2.116.34_0 B1B2.116.34_1 B1B2.116.34_2 A1B2.90.00_0 A1B2.90.00_1 A1B2.90.00_2 B3B2.116.34_0 B3B2.116.34_1 B3B2.116.34_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_4_1 :B2_6_0 :B2_17_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_18_0 :B2_12_0 :B2_13_0 :B2_19_0 :B2_19_1" shape="406.24,581.29 421.46,576.34 421.79,572.82 422.82,570.33 424.44,567.34 426.63,563.86 429.40,559.89 416.46,550.49 415.02,551.87 414.39,551.97 413.82,551.68 413.32,550.99 412.87,549.92 397.66,554.86 397.92,556.84 397.63,557.41 397.06,557.70 396.22,557.70 395.09,557.43 390.14,572.65 394.72,574.23 398.54,575.75 401.60,577.22 403.90,578.63 405.45,579.99">
        <request index="0"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="1"  response="1100000000000000" foes="1111100011000000" cont="0"/>
        <request index="2"  response="1100000010000000" foes="1111100011000000" cont="0"/>
        <request index="3"  response="1100011010000000" foes="1110011011000000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="1100011000000000" cont="0"/>
        <request index="5"  response="0000011000000000" foes="1100011000000000" cont="0"/>
        <request index="6"  response="0000111000001110" foes="1100111000001110" cont="0"/>
        <request index="7"  response="0010111000001110" foes="0010111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="0100000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1100000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1100000010000110" foes="1110000011000110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111000001110" foes="0000111010001110" cont="0"/>
        <request index="14" response="0000111001111110" foes="0000111001111110" cont="1"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="1"/>
    </junction>
    <junction id="B2A1.90.00" type="priority" x="383.54" y="485.53" incLanes="B2A1_0 B2A1_1" intLanes=":B2A1.90.00_0_0 :B2A1.90.00_0_1 :B2A1.90.00_0_2" shape="377.17,491.81 383.26,489.83 383.11,486.69 383.97,484.38 384.15,483.01 383.82,481.24 374.69,484.20">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2B1.116.34" type="priority" x="479.73" y="477.01" incLanes="B2B1_0 B2B1_1" intLanes=":B2B1.116.34_0_0 :B2B1.116.34_0_1 :B2B1.116.34_0_2" shape="483.38,474.71 475.61,469.07 470.91,475.54 476.09,479.31 478.54,477.34 480.93,476.68 482.14,476.02">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2B3.116.34" type="priority" x="300.71" y="535.18" incLanes="B2B3_0 B2B3_1" intLanes=":B2B3.116.34_0_0 :B2B3.116.34_0_1 :B2B3.116.34_0_2" shape="302.04,544.02 304.02,537.94 301.39,536.21 300.02,534.15 299.02,533.20 297.39,532.42 294.43,541.55">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2C2.90.00" type="priority" x="439.16" y="656.72" incLanes="B2C2_0 B2C2_1" intLanes=":B2C2.90.00_0_0 :B2C2.90.00_0_1 :B2C2.90.00_0_2" shape="438.88,661.02 448.01,658.06 445.53,650.45 439.44,652.43 439.59,655.57 438.73,657.88 438.55,659.25">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="243.65" y="516.64" incLanes="B2B3.116.34_0 B2B3.116.34_1 B2B3.116.34_2 A1B3.90.00_0 A1B3.90.00_1 A1B3.90.00_2 B4B3.116.34_0 B4B3.116.34_1 B4B3.116.34_2 C3B3.90.00_0 C3B3.90.00_1 C3B3.90.00_2" intLanes=":B3_0_0 :B3_0_1 :B3_2_0 :B3_16_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_17_0 :B3_8_0 :B3_9_0 :B3_18_0 :B3_18_1 :B3_12_0 :B3_13_0 :B3_13_1 :B3_19_0" shape="259.91,530.34 264.85,515.12 263.10,514.17 262.81,513.60 262.91,512.97 263.41,512.28 264.29,511.53 254.89,498.58 253.09,499.44 252.46,499.35 252.01,498.89 251.74,498.09 251.65,496.93 235.65,496.93 235.56,501.77 235.29,505.88 234.84,509.24 234.21,511.87 233.40,513.76 232.41,514.91 241.81,527.86 245.26,527.09 247.95,527.30 251.29,527.92 255.28,528.93">
        <request index="0"  response="0000000001100000" foes="0000110001100000" cont="0"/>
        <request index="1"  response="0000000001100000" foes="0000110001100000" cont="0"/>
        <request index="2"  response="1110000011100000" foes="1110110011100000" cont="0"/>
        <request index="3"  response="1110001011100000" foes="1110001011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="5"  response="0000010000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000110000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110110000001000" foes="0110111000001100" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011100000" foes="1110000011101000" cont="0"/>
        <request index="10" response="1110000011100111" foes="1110000011100111" cont="1"/>
        <request index="11" response="1110000011100111" foes="1110000011100111" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000110000000000" foes="0000111110001100" cont="0"/>
        <request index="14" response="0000110000001000" foes="0000111110001100" cont="0"/>
        <request index="15" response="0000110001101000" foes="0000111001101100" cont="1"/>
    </junction>
    <junction id="B3A1.90.00" type="priority" x="316.46" y="463.74" incLanes="B3A1_0 B3A1_1" intLanes=":B3A1.90.00_0_0 :B3A1.90.00_0_1 :B3A1.90.00_0_2" shape="320.64,462.68 314.99,454.91 308.52,459.61 312.28,464.79 315.22,463.68 317.70,463.79 319.05,463.54">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B3B2.116.34" type="priority" x="354.29" y="552.59" incLanes="B3B2_0 B3B2_1" intLanes=":B3B2.116.34_0_0 :B3B2.116.34_0_1 :B3B2.116.34_0_2" shape="357.60,555.35 360.56,546.22 352.95,543.75 350.97,549.83 353.60,551.56 354.97,553.62 355.97,554.57">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B3B4.116.34" type="priority" x="243.65" y="400.30" incLanes="B3B4_0 B3B4_1" intLanes=":B3B4.116.34_0_0 :B3B4.116.34_0_1 :B3B4.116.34_0_2" shape="235.65,404.30 242.05,404.30 242.88,401.27 244.42,399.33 245.01,398.09 245.25,396.30 235.65,396.30">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B3C3.90.00" type="priority" x="170.83" y="569.54" incLanes="B3C3_0 B3C3_1" intLanes=":B3C3.90.00_0_0 :B3C3.90.00_0_1 :B3C3.90.00_0_2" shape="178.77,573.66 175.01,568.48 172.07,569.59 169.59,569.48 168.24,569.73 166.65,570.59 172.30,578.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B4" type="traffic_light" x="243.65" y="340.30" incLanes="B3B4.116.34_0 B3B4.116.34_1 B3B4.116.34_2 A1B4.90.00_0 A1B4.90.00_1 A1B4.90.00_2 B5B4.116.34_0 B5B4.116.34_1 B5B4.116.34_2 C4B4.90.00_0 C4B4.90.00_1 C4B4.90.00_2" intLanes=":B4_0_0 :B4_0_1 :B4_2_0 :B4_16_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_17_0 :B4_8_0 :B4_9_0 :B4_18_0 :B4_18_1 :B4_12_0 :B4_13_0 :B4_13_1 :B4_19_0" shape="235.65,360.00 251.65,360.00 252.01,358.04 252.46,357.59 253.09,357.49 253.90,357.75 254.89,358.35 264.29,345.41 262.91,343.97 262.81,343.34 263.10,342.77 263.78,342.27 264.85,341.82 259.91,326.60 255.28,328.02 251.29,329.03 247.96,329.64 245.26,329.85 243.21,329.67 241.81,329.08 232.41,342.03 234.21,345.07 234.84,347.70 235.29,351.06 235.56,355.17">
        <request index="0"  response="0000000001100000" foes="0000110001100000" cont="0"/>
        <request index="1"  response="0000000001100000" foes="0000110001100000" cont="0"/>
        <request index="2"  response="1110000011100000" foes="1110110011100000" cont="0"/>
        <request index="3"  response="1110001011100000" foes="1110001011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="5"  response="0000010000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000110000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110110000001000" foes="0110111000001100" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011100000" foes="1110000011101000" cont="0"/>
        <request index="10" response="1110000011100111" foes="1110000011100111" cont="1"/>
        <request index="11" response="1110000011100111" foes="1110000011100111" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000110000000000" foes="0000111110001100" cont="0"/>
        <request index="14" response="0000110000001000" foes="0000111110001100" cont="0"/>
        <request index="15" response="0000110001101000" foes="0000111001101100" cont="1"/>
    </junction>
    <junction id="B4A1.90.00" type="priority" x="316.46" y="393.20" incLanes="B4A1_0 B4A1_1" intLanes=":B4A1.90.00_0_0 :B4A1.90.00_0_1 :B4A1.90.00_0_2" shape="318.76,396.85 324.40,389.08 317.93,384.38 314.16,389.56 316.13,392.01 316.79,394.40 317.45,395.61">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B4B3.116.34" type="priority" x="243.65" y="456.64" incLanes="B4B3_0 B4B3_1" intLanes=":B4B3.116.34_0_0 :B4B3.116.34_0_1 :B4B3.116.34_0_2" shape="242.05,460.64 251.65,460.64 251.65,452.64 245.25,452.64 244.42,455.67 242.88,457.61 242.29,458.85">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B4B5.116.34" type="priority" x="354.29" y="304.35" incLanes="B4B5_0 B4B5_1" intLanes=":B4B5.116.34_0_0 :B4B5.116.34_0_1 :B4B5.116.34_0_2" shape="358.58,304.63 355.62,295.50 348.01,297.98 349.99,304.07 353.13,303.92 355.44,304.78 356.81,304.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B4C4.90.00" type="priority" x="170.83" y="287.40" incLanes="B4C4_0 B4C4_1" intLanes=":B4C4.90.00_0_0 :B4C4.90.00_0_1 :B4C4.90.00_0_2" shape="169.36,296.23 173.13,291.05 171.16,288.60 170.50,286.21 169.84,285.00 168.53,283.76 162.89,291.53">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B5" type="traffic_light" x="411.35" y="285.81" incLanes="B1B5.116.34_0 B1B5.116.34_1 B1B5.116.34_2 C5B5.90.00_0 C5B5.90.00_1 C5B5.90.00_2 B4B5.116.34_0 B4B5.116.34_1 B4B5.116.34_2 A1B5.90.00_0 A1B5.90.00_1 A1B5.90.00_2" intLanes=":B5_0_0 :B5_1_0 :B5_16_0 :B5_16_1 :B5_4_0 :B5_5_0 :B5_5_1 :B5_17_0 :B5_8_0 :B5_8_1 :B5_10_0 :B5_18_0 :B5_12_0 :B5_13_0 :B5_13_1 :B5_19_0" shape="416.46,306.45 429.40,297.04 426.63,293.07 424.44,289.60 422.83,286.61 421.79,284.12 421.33,282.11 421.46,280.60 406.24,275.66 403.90,278.31 401.60,279.72 398.54,281.18 394.72,282.71 390.14,284.29 395.09,299.51 397.06,299.24 397.63,299.53 397.92,300.10 397.93,300.95 397.65,302.07 412.87,307.02 413.82,305.26 414.39,304.97 415.02,305.07 415.71,305.56">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1110000011100000" foes="1110100011100000" cont="0"/>
        <request index="2"  response="1110011111100000" foes="1110011111100000" cont="1"/>
        <request index="3"  response="1110011111100000" foes="1110011111100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="5"  response="0000000000001100" foes="1000110000001111" cont="0"/>
        <request index="6"  response="0000100000001100" foes="1000110000001111" cont="0"/>
        <request index="7"  response="0110100000001100" foes="0110110000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000001100" cont="0"/>
        <request index="9"  response="0110000000000000" foes="0110000000001100" cont="0"/>
        <request index="10" response="1110000011100000" foes="1110000011101100" cont="0"/>
        <request index="11" response="1110000011100010" foes="1110000011100010" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000100000000100" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001100" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101100" foes="0000110001101110" cont="1"/>
    </junction>
    <junction id="B5A1.90.00" type="priority" x="383.54" y="371.41" incLanes="B5A1_0 B5A1_1" intLanes=":B5A1.90.00_0_0 :B5A1.90.00_0_1 :B5A1.90.00_0_2" shape="392.38,370.07 386.30,368.09 384.57,370.72 382.51,372.09 381.56,373.09 380.78,374.72 389.91,377.68">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B5B1.116.34" type="priority" x="479.73" y="379.93" incLanes="B5B1_0 B5B1_1" intLanes=":B5B1.116.34_0_0 :B5B1.116.34_0_1 :B5B1.116.34_0_2" shape="480.79,384.11 488.56,378.46 483.86,371.99 478.68,375.75 479.79,378.69 479.68,381.17 479.93,382.52">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B5B4.116.34" type="priority" x="300.71" y="321.76" incLanes="B5B4_0 B5B4_1" intLanes=":B5B4.116.34_0_0 :B5B4.116.34_0_1 :B5B4.116.34_0_2" shape="306.98,328.13 305.00,322.04 301.86,322.19 299.55,321.33 298.18,321.15 296.41,321.48 299.37,330.61">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B5C5.90.00" type="priority" x="439.16" y="200.22" incLanes="B5C5_0 B5C5_1" intLanes=":B5C5.90.00_0_0 :B5C5.90.00_0_1 :B5C5.90.00_0_2" shape="441.92,196.90 432.79,193.94 430.32,201.55 436.40,203.53 438.13,200.90 440.19,199.53 441.14,198.53">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="665.00" y="428.47" incLanes="D1C1.90.00_0 D1C1.90.00_1 D1C1.90.00_2 C5C1.292.67_0 C5C1.292.67_1 C5C1.292.67_2 B1C1.90.00_0 B1C1.90.00_1 B1C1.90.00_2 C2C1.292.67_0 C2C1.292.67_1 C2C1.292.67_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_4_1 :C1_6_0 :C1_17_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_18_0 :C1_12_0 :C1_13_0 :C1_19_0 :C1_19_1" shape="673.07,436.47 673.07,420.47 669.83,419.07 667.78,417.31 665.43,414.85 662.81,411.69 659.89,407.83 646.94,417.23 647.81,419.03 647.71,419.66 647.26,420.11 646.45,420.38 645.29,420.47 645.29,436.47 647.26,436.83 647.71,437.28 647.81,437.91 647.55,438.72 646.95,439.71 659.89,449.11 662.81,445.25 665.43,442.09 667.78,439.63 669.83,437.87 671.59,436.82">
        <request index="0"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="1"  response="1100000000000000" foes="1111100011000000" cont="0"/>
        <request index="2"  response="1100000010000000" foes="1111100011000000" cont="0"/>
        <request index="3"  response="1100011010000000" foes="1110011011000000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="1100011000000000" cont="0"/>
        <request index="5"  response="0000011000000000" foes="1100011000000000" cont="0"/>
        <request index="6"  response="0000111000001110" foes="1100111000001110" cont="0"/>
        <request index="7"  response="0010111000001110" foes="0010111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="0100000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1100000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1100000010000110" foes="1110000011000110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111000001110" foes="0000111010001110" cont="0"/>
        <request index="14" response="0000111001111110" foes="0000111001111110" cont="1"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="1"/>
    </junction>
    <junction id="C1B1.90.00" type="priority" x="575.00" y="428.47" incLanes="C1B1_0 C1B1_1" intLanes=":C1B1.90.00_0_0 :C1B1.90.00_0_1 :C1B1.90.00_0_2" shape="579.00,436.47 579.00,430.07 575.97,429.24 574.03,427.70 572.79,427.11 571.00,426.87 571.00,436.47">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1C2.292.67" type="priority" x="492.97" y="665.25" incLanes="C1C2_0 C1C2_1" intLanes=":C1C2.292.67_0_0 :C1C2.292.67_0_1 :C1C2.292.67_0_2" shape="501.79,666.71 496.61,662.95 494.16,664.92 491.78,665.58 490.57,666.24 489.33,667.55 497.09,673.19">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1C5.292.67" type="priority" x="492.97" y="191.69" incLanes="C1C5_0 C1C5_1" intLanes=":C1C5.292.67_0_0 :C1C5.292.67_0_1 :C1C5.292.67_0_2" shape="488.85,199.63 494.03,195.86 492.92,192.93 493.02,190.45 492.77,189.10 491.91,187.52 484.14,193.16">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="457.70" y="713.79" incLanes="D2C2.90.00_0 D2C2.90.00_1 D2C2.90.00_2 C1C2.292.67_0 C1C2.292.67_1 C1C2.292.67_2 B2C2.90.00_0 B2C2.90.00_1 B2C2.90.00_2 C3C2.292.67_0 C3C2.292.67_1 C3C2.292.67_2" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_4_1 :C2_6_0 :C2_17_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_18_0 :C2_12_0 :C2_13_0 :C2_19_0 :C2_19_1" shape="452.59,723.95 467.81,719.00 468.14,715.48 469.18,712.99 470.79,710.00 472.98,706.52 475.76,702.56 462.81,693.15 461.37,694.53 460.74,694.63 460.17,694.33 459.67,693.65 459.22,692.58 444.01,697.52 444.27,699.50 443.98,700.07 443.41,700.36 442.57,700.36 441.44,700.09 436.49,715.31 441.07,716.89 444.89,718.41 447.95,719.88 450.25,721.29 451.80,722.65">
        <request index="0"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="1"  response="1100000000000000" foes="1111100011000000" cont="0"/>
        <request index="2"  response="1100000010000000" foes="1111100011000000" cont="0"/>
        <request index="3"  response="1100011010000000" foes="1110011011000000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="1100011000000000" cont="0"/>
        <request index="5"  response="0000011000000000" foes="1100011000000000" cont="0"/>
        <request index="6"  response="0000111000001110" foes="1100111000001110" cont="0"/>
        <request index="7"  response="0010111000001110" foes="0010111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="0100000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1100000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1100000010000110" foes="1110000011000110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111000001110" foes="0000111010001110" cont="0"/>
        <request index="14" response="0000111001111110" foes="0000111001111110" cont="1"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="1"/>
    </junction>
    <junction id="C2B2.90.00" type="priority" x="429.89" y="628.19" incLanes="C2B2_0 C2B2_1" intLanes=":C2B2.90.00_0_0 :C2B2.90.00_0_1 :C2B2.90.00_0_2" shape="423.52,634.47 429.61,632.49 429.46,629.35 430.32,627.04 430.50,625.67 430.17,623.90 421.04,626.86">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2C1.292.67" type="priority" x="629.73" y="477.01" incLanes="C2C1_0 C2C1_1" intLanes=":C2C1.292.67_0_0 :C2C1.292.67_0_1 :C2C1.292.67_0_2" shape="633.38,474.71 625.61,469.07 620.91,475.54 626.09,479.31 628.54,477.34 630.93,476.68 632.14,476.02">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2C3.292.67" type="priority" x="179.36" y="623.35" incLanes="C2C3_0 C2C3_1" intLanes=":C2C3.292.67_0_0 :C2C3.292.67_0_1 :C2C3.292.67_0_2" shape="180.69,632.19 182.66,626.11 180.04,624.38 178.67,622.31 177.67,621.36 176.05,620.58 173.08,629.71">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="122.29" y="604.81" incLanes="C2C3.292.67_0 C2C3.292.67_1 C2C3.292.67_2 B3C3.90.00_0 B3C3.90.00_1 B3C3.90.00_2 C4C3.292.67_0 C4C3.292.67_1 C4C3.292.67_2 D3C3.90.00_0 D3C3.90.00_1 D3C3.90.00_2" intLanes=":C3_0_0 :C3_0_1 :C3_2_0 :C3_16_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_17_0 :C3_8_0 :C3_9_0 :C3_18_0 :C3_18_1 :C3_12_0 :C3_13_0 :C3_13_1 :C3_19_0" shape="138.56,618.50 143.50,603.28 141.75,602.33 141.46,601.77 141.56,601.14 142.05,600.45 142.93,599.69 133.53,586.75 131.73,587.61 131.10,587.52 130.65,587.06 130.38,586.26 130.29,585.10 114.29,585.10 114.20,589.94 113.93,594.05 113.48,597.41 112.85,600.04 112.04,601.93 111.05,603.08 120.46,616.02 123.91,615.25 126.60,615.47 129.94,616.08 133.93,617.09">
        <request index="0"  response="0000000001100000" foes="0000110001100000" cont="0"/>
        <request index="1"  response="0000000001100000" foes="0000110001100000" cont="0"/>
        <request index="2"  response="1110000011100000" foes="1110110011100000" cont="0"/>
        <request index="3"  response="1110001011100000" foes="1110001011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="5"  response="0000010000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000110000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110110000001000" foes="0110111000001100" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011100000" foes="1110000011101000" cont="0"/>
        <request index="10" response="1110000011100111" foes="1110000011100111" cont="1"/>
        <request index="11" response="1110000011100111" foes="1110000011100111" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000110000000000" foes="0000111110001100" cont="0"/>
        <request index="14" response="0000110000001000" foes="0000111110001100" cont="0"/>
        <request index="15" response="0000110001101000" foes="0000111001101100" cont="1"/>
    </junction>
    <junction id="C3B3.90.00" type="priority" x="195.10" y="551.90" incLanes="C3B3_0 C3B3_1" intLanes=":C3B3.90.00_0_0 :C3B3.90.00_0_1 :C3B3.90.00_0_2" shape="199.28,550.85 193.63,543.08 187.16,547.78 190.92,552.96 193.86,551.85 196.34,551.96 197.69,551.71">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C3C2.292.67" type="priority" x="400.64" y="695.25" incLanes="C3C2_0 C3C2_1" intLanes=":C3C2.292.67_0_0 :C3C2.292.67_0_1 :C3C2.292.67_0_2" shape="403.95,698.00 406.92,688.87 399.31,686.40 397.33,692.49 399.96,694.21 401.32,696.28 402.32,697.23">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C3C4.292.67" type="priority" x="122.29" y="312.13" incLanes="C3C4_0 C3C4_1" intLanes=":C3C4.292.67_0_0 :C3C4.292.67_0_1 :C3C4.292.67_0_2" shape="114.29,316.13 120.69,316.13 121.52,313.10 123.06,311.16 123.65,309.92 123.89,308.13 114.29,308.13">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C4" type="traffic_light" x="122.29" y="252.13" incLanes="C3C4.292.67_0 C3C4.292.67_1 C3C4.292.67_2 B4C4.90.00_0 B4C4.90.00_1 B4C4.90.00_2 C5C4.292.67_0 C5C4.292.67_1 C5C4.292.67_2 D4C4.90.00_0 D4C4.90.00_1 D4C4.90.00_2" intLanes=":C4_0_0 :C4_0_1 :C4_2_0 :C4_16_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_17_0 :C4_8_0 :C4_9_0 :C4_18_0 :C4_18_1 :C4_12_0 :C4_13_0 :C4_13_1 :C4_19_0" shape="114.29,271.84 130.29,271.84 130.65,269.88 131.10,269.42 131.73,269.33 132.54,269.58 133.53,270.19 142.93,257.24 141.55,255.80 141.45,255.17 141.74,254.60 142.42,254.10 143.50,253.65 138.55,238.44 133.92,239.85 129.94,240.86 126.60,241.47 123.91,241.68 121.86,241.50 120.46,240.91 111.05,253.86 112.85,256.90 113.48,259.53 113.93,262.89 114.20,267.00">
        <request index="0"  response="0000000001100000" foes="0000110001100000" cont="0"/>
        <request index="1"  response="0000000001100000" foes="0000110001100000" cont="0"/>
        <request index="2"  response="1110000011100000" foes="1110110011100000" cont="0"/>
        <request index="3"  response="1110001011100000" foes="1110001011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="5"  response="0000010000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000110000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110110000001000" foes="0110111000001100" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011100000" foes="1110000011101000" cont="0"/>
        <request index="10" response="1110000011100111" foes="1110000011100111" cont="1"/>
        <request index="11" response="1110000011100111" foes="1110000011100111" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000110000000000" foes="0000111110001100" cont="0"/>
        <request index="14" response="0000110000001000" foes="0000111110001100" cont="0"/>
        <request index="15" response="0000110001101000" foes="0000111001101100" cont="1"/>
    </junction>
    <junction id="C4B4.90.00" type="priority" x="195.10" y="305.03" incLanes="C4B4_0 C4B4_1" intLanes=":C4B4.90.00_0_0 :C4B4.90.00_0_1 :C4B4.90.00_0_2" shape="197.40,308.68 203.04,300.91 196.57,296.21 192.80,301.39 194.77,303.84 195.43,306.23 196.09,307.44">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C4C3.292.67" type="priority" x="122.29" y="544.81" incLanes="C4C3_0 C4C3_1" intLanes=":C4C3.292.67_0_0 :C4C3.292.67_0_1 :C4C3.292.67_0_2" shape="120.69,548.81 130.29,548.81 130.29,540.81 123.89,540.81 123.06,543.84 121.52,545.78 120.93,547.02">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C4C5.292.67" type="priority" x="400.64" y="161.69" incLanes="C4C5_0 C4C5_1" intLanes=":C4C5.292.67_0_0 :C4C5.292.67_0_1 :C4C5.292.67_0_2" shape="404.94,161.98 401.97,152.85 394.36,155.32 396.34,161.41 399.48,161.26 401.80,162.13 403.16,162.31">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C5" type="traffic_light" x="457.70" y="143.15" incLanes="C1C5.292.67_0 C1C5.292.67_1 C1C5.292.67_2 D5C5.90.00_0 D5C5.90.00_1 D5C5.90.00_2 C4C5.292.67_0 C4C5.292.67_1 C4C5.292.67_2 B5C5.90.00_0 B5C5.90.00_1 B5C5.90.00_2" intLanes=":C5_0_0 :C5_1_0 :C5_16_0 :C5_16_1 :C5_4_0 :C5_5_0 :C5_5_1 :C5_17_0 :C5_8_0 :C5_8_1 :C5_10_0 :C5_18_0 :C5_12_0 :C5_13_0 :C5_13_1 :C5_19_0" shape="462.81,163.79 475.75,154.38 472.98,150.41 470.79,146.94 469.18,143.95 468.14,141.46 467.69,139.45 467.81,137.94 452.59,133.00 450.25,135.65 447.95,137.06 444.89,138.52 441.07,140.05 436.49,141.63 441.44,156.85 443.41,156.58 443.98,156.87 444.27,157.44 444.28,158.29 444.00,159.41 459.22,164.36 460.17,162.60 460.74,162.31 461.37,162.41 462.06,162.90">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1110000011100000" foes="1110100011100000" cont="0"/>
        <request index="2"  response="1110011111100000" foes="1110011111100000" cont="1"/>
        <request index="3"  response="1110011111100000" foes="1110011111100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="5"  response="0000000000001100" foes="1000110000001111" cont="0"/>
        <request index="6"  response="0000100000001100" foes="1000110000001111" cont="0"/>
        <request index="7"  response="0110100000001100" foes="0110110000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000001100" cont="0"/>
        <request index="9"  response="0110000000000000" foes="0110000000001100" cont="0"/>
        <request index="10" response="1110000011100000" foes="1110000011101100" cont="0"/>
        <request index="11" response="1110000011100010" foes="1110000011100010" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000100000000100" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001100" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101100" foes="0000110001101110" cont="1"/>
    </junction>
    <junction id="C5B5.90.00" type="priority" x="429.89" y="228.75" incLanes="C5B5_0 C5B5_1" intLanes=":C5B5.90.00_0_0 :C5B5.90.00_0_1 :C5B5.90.00_0_2" shape="438.73,227.41 432.65,225.43 430.92,228.06 428.86,229.43 427.91,230.43 427.13,232.06 436.26,235.02">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C5C1.292.67" type="priority" x="629.73" y="379.93" incLanes="C5C1_0 C5C1_1" intLanes=":C5C1.292.67_0_0 :C5C1.292.67_0_1 :C5C1.292.67_0_2" shape="630.79,384.11 638.56,378.46 633.86,371.99 628.68,375.75 629.79,378.69 629.68,381.17 629.93,382.52">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C5C4.292.67" type="priority" x="179.36" y="233.59" incLanes="C5C4_0 C5C4_1" intLanes=":C5C4.292.67_0_0 :C5C4.292.67_0_1 :C5C4.292.67_0_2" shape="185.63,239.96 183.65,233.87 180.51,234.02 178.20,233.16 176.83,232.98 175.06,233.31 178.02,242.44">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1" type="dead_end" x="815.00" y="428.47" incLanes="C1D1_0 C1D1_1" intLanes="" shape="815.00,430.07 815.00,420.47 815.00,426.87"/>
    <junction id="D1C1.90.00" type="priority" x="725.00" y="428.47" incLanes="D1C1_0 D1C1_1" intLanes=":D1C1.90.00_0_0 :D1C1.90.00_0_1 :D1C1.90.00_0_2" shape="729.00,436.47 729.00,430.07 725.97,429.24 724.03,427.70 722.79,427.11 721.00,426.87 721.00,436.47">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D2" type="dead_end" x="504.06" y="856.45" incLanes="C2D2_0 C2D2_1" intLanes="" shape="502.53,856.95 511.67,853.98 505.58,855.96"/>
    <junction id="D2C2.90.00" type="priority" x="476.24" y="770.85" incLanes="D2C2_0 D2C2_1" intLanes=":D2C2.90.00_0_0 :D2C2.90.00_0_1 :D2C2.90.00_0_2" shape="469.87,777.13 475.96,775.15 475.81,772.01 476.68,769.69 476.86,768.33 476.53,766.55 467.40,769.52">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D3" type="dead_end" x="0.94" y="692.97" incLanes="C3D3_0 C3D3_1" intLanes="" shape="0.00,691.68 5.64,699.45 1.88,694.27"/>
    <junction id="D3C3.90.00" type="priority" x="73.75" y="640.07" incLanes="D3C3_0 D3C3_1" intLanes=":D3C3.90.00_0_0 :D3C3.90.00_0_1 :D3C3.90.00_0_2" shape="77.93,639.02 72.28,631.25 65.81,635.95 69.57,641.13 72.51,640.02 74.99,640.13 76.34,639.88">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D4" type="dead_end" x="0.94" y="163.97" incLanes="C4D4_0 C4D4_1" intLanes="" shape="1.88,162.67 -3.76,170.44 0.00,165.26"/>
    <junction id="D4C4.90.00" type="priority" x="73.75" y="216.87" incLanes="D4C4_0 D4C4_1" intLanes=":D4C4.90.00_0_0 :D4C4.90.00_0_1 :D4C4.90.00_0_2" shape="76.05,220.51 81.69,212.74 75.22,208.04 71.45,213.22 73.42,215.67 74.08,218.06 74.74,219.27">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D5" type="dead_end" x="504.06" y="0.49" incLanes="C5D5_0 C5D5_1" intLanes="" shape="505.58,0.98 496.45,-1.98 502.53,-0.01"/>
    <junction id="D5C5.90.00" type="priority" x="476.24" y="86.09" incLanes="D5C5_0 D5C5_1" intLanes=":D5C5.90.00_0_0 :D5C5.90.00_0_1 :D5C5.90.00_0_2" shape="485.09,84.76 479.00,82.78 477.28,85.41 475.21,86.77 474.26,87.77 473.49,89.40 482.62,92.37">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>

    <junction id=":A1_29_0" type="internal" x="368.15" y="435.10" incLanes=":A1_4_0 B5A1.90.00_0 B5A1.90.00_1" intLanes=":A1_6_0 :A1_6_1 :A1_8_0 :A1_8_1 :A1_10_0 :A1_11_0 :A1_12_0 :A1_12_1 :A1_18_0 :A1_18_1 :A1_20_0 :A1_20_1 :A1_26_0 :A1_26_1 :A1_28_0"/>
    <junction id=":A1_30_0" type="internal" x="372.28" y="427.52" incLanes=":A1_10_0 B4A1.90.00_0 B4A1.90.00_1" intLanes=":A1_2_0 :A1_2_1 :A1_4_0 :A1_12_0 :A1_12_1 :A1_14_0 :A1_14_1 :A1_16_0 :A1_17_0 :A1_18_0 :A1_18_1 :A1_24_0 :A1_24_1 :A1_26_0 :A1_26_1"/>
    <junction id=":A1_31_0" type="internal" x="367.71" y="418.33" incLanes=":A1_16_0 B2A1.90.00_0 B2A1.90.00_1" intLanes=":A1_1_0 :A1_2_0 :A1_2_1 :A1_8_0 :A1_8_1 :A1_10_0 :A1_18_0 :A1_18_1 :A1_20_0 :A1_20_1 :A1_22_0 :A1_23_0 :A1_24_0 :A1_24_1"/>
    <junction id=":A1_32_0" type="internal" x="355.23" y="421.86" incLanes=":A1_22_0 B1A1.90.00_0 B1A1.90.00_1 B1A1.90.00_2" intLanes=":A1_0_0 :A1_1_0 :A1_6_0 :A1_6_1 :A1_8_0 :A1_8_1 :A1_14_0 :A1_14_1 :A1_16_0 :A1_24_0 :A1_24_1 :A1_26_0 :A1_26_1 :A1_28_0"/>
    <junction id=":B1_16_0" type="internal" x="518.30" y="427.76" incLanes=":B1_3_0 A1B1.90.00_0 A1B1.90.00_1" intLanes=":B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_14_0 :B1_14_1"/>
    <junction id=":B1_17_0" type="internal" x="506.63" y="419.61" incLanes=":B1_7_0 B2B1.116.34_0 B2B1.116.34_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0"/>
    <junction id=":B1_18_0" type="internal" x="498.95" y="429.19" incLanes=":B1_11_0 C1B1.90.00_0 C1B1.90.00_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_6_0 :B1_7_0 :B1_13_0 :B1_14_0 :B1_14_1"/>
    <junction id=":B1_19_0" type="internal" x="509.42" y="431.85" incLanes=":B1_14_0 B5B1.116.34_0 B5B1.116.34_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_4_1 :B1_6_0 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B1_19_1" type="internal" x="506.08" y="440.94" incLanes=":B1_14_1 B5B1.116.34_0 B5B1.116.34_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_4_1 :B1_6_0 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B2_16_0" type="internal" x="413.05" y="574.06" incLanes=":B2_3_0 A1B2.90.00_0 A1B2.90.00_1" intLanes=":B2_6_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_14_0 :B2_14_1"/>
    <junction id=":B2_17_0" type="internal" x="417.20" y="560.43" incLanes=":B2_7_0 B3B2.116.34_0 B3B2.116.34_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0"/>
    <junction id=":B2_18_0" type="internal" x="405.71" y="556.09" incLanes=":B2_11_0 C2B2.90.00_0 C2B2.90.00_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_6_0 :B2_7_0 :B2_13_0 :B2_14_0 :B2_14_1"/>
    <junction id=":B2_19_0" type="internal" x="406.42" y="566.87" incLanes=":B2_14_0 B1B2.116.34_0 B1B2.116.34_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_4_1 :B2_6_0 :B2_9_0 :B2_9_1 :B2_11_0"/>
    <junction id=":B2_19_1" type="internal" x="396.74" y="566.51" incLanes=":B2_14_1 B1B2.116.34_0 B1B2.116.34_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_4_1 :B2_6_0 :B2_9_0 :B2_9_1 :B2_11_0"/>
    <junction id=":B3_16_0" type="internal" x="255.62" y="518.89" incLanes=":B3_3_0 B4B3.116.34_0 B4B3.116.34_1" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_17_0" type="internal" x="256.20" y="506.63" incLanes=":B3_7_0 C3B3.90.00_0 C3B3.90.00_1" intLanes=":B3_2_0 :B3_3_0 :B3_9_0 :B3_10_0 :B3_10_1 :B3_12_0 :B3_13_0 :B3_13_1"/>
    <junction id=":B3_18_0" type="internal" x="246.17" y="510.63" incLanes=":B3_10_0 B2B3.116.34_0 B2B3.116.34_1" intLanes=":B3_0_0 :B3_0_1 :B3_2_0 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_18_1" type="internal" x="243.53" y="501.31" incLanes=":B3_10_1 B2B3.116.34_0 B2B3.116.34_1" intLanes=":B3_0_0 :B3_0_1 :B3_2_0 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_19_0" type="internal" x="241.38" y="519.16" incLanes=":B3_15_0 A1B3.90.00_0 A1B3.90.00_1" intLanes=":B3_2_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_9_0 :B3_10_0 :B3_10_1"/>
    <junction id=":B4_16_0" type="internal" x="245.21" y="352.39" incLanes=":B4_3_0 B5B4.116.34_0 B5B4.116.34_1" intLanes=":B4_5_0 :B4_5_1 :B4_7_0 :B4_8_0 :B4_9_0 :B4_13_0 :B4_13_1 :B4_15_0"/>
    <junction id=":B4_17_0" type="internal" x="257.06" y="349.16" incLanes=":B4_7_0 C4B4.90.00_0 C4B4.90.00_1" intLanes=":B4_2_0 :B4_3_0 :B4_9_0 :B4_10_0 :B4_10_1 :B4_12_0 :B4_13_0 :B4_13_1"/>
    <junction id=":B4_18_0" type="internal" x="250.14" y="340.85" incLanes=":B4_10_0 B3B4.116.34_0 B3B4.116.34_1" intLanes=":B4_0_0 :B4_0_1 :B4_2_0 :B4_5_0 :B4_5_1 :B4_7_0 :B4_13_0 :B4_13_1 :B4_15_0"/>
    <junction id=":B4_18_1" type="internal" x="258.18" y="335.45" incLanes=":B4_10_1 B3B4.116.34_0 B3B4.116.34_1" intLanes=":B4_0_0 :B4_0_1 :B4_2_0 :B4_5_0 :B4_5_1 :B4_7_0 :B4_13_0 :B4_13_1 :B4_15_0"/>
    <junction id=":B4_19_0" type="internal" x="240.55" y="338.93" incLanes=":B4_15_0 A1B4.90.00_0 A1B4.90.00_1" intLanes=":B4_2_0 :B4_3_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_9_0 :B4_10_0 :B4_10_1"/>
    <junction id=":B5_16_0" type="internal" x="412.84" y="292.15" incLanes=":B5_2_0 B4B5.116.34_0 B4B5.116.34_1" intLanes=":B5_5_0 :B5_5_1 :B5_7_0 :B5_8_0 :B5_8_1 :B5_10_0 :B5_13_0 :B5_13_1 :B5_15_0"/>
    <junction id=":B5_16_1" type="internal" x="420.45" y="298.13" incLanes=":B5_2_1 B4B5.116.34_0 B4B5.116.34_1" intLanes=":B5_5_0 :B5_5_1 :B5_7_0 :B5_8_0 :B5_8_1 :B5_10_0 :B5_13_0 :B5_13_1 :B5_15_0"/>
    <junction id=":B5_17_0" type="internal" x="411.70" y="282.45" incLanes=":B5_7_0 A1B5.90.00_0 A1B5.90.00_1" intLanes=":B5_1_0 :B5_2_0 :B5_2_1 :B5_10_0 :B5_11_0 :B5_12_0 :B5_13_0 :B5_13_1"/>
    <junction id=":B5_18_0" type="internal" x="400.34" y="291.03" incLanes=":B5_11_0 B1B5.116.34_0 B1B5.116.34_1" intLanes=":B5_0_0 :B5_1_0 :B5_5_0 :B5_5_1 :B5_7_0 :B5_13_0 :B5_13_1 :B5_15_0"/>
    <junction id=":B5_19_0" type="internal" x="407.08" y="301.29" incLanes=":B5_15_0 C5B5.90.00_0 C5B5.90.00_1" intLanes=":B5_1_0 :B5_2_0 :B5_2_1 :B5_4_0 :B5_5_0 :B5_5_1 :B5_10_0 :B5_11_0"/>
    <junction id=":C1_16_0" type="internal" x="668.30" y="427.76" incLanes=":C1_3_0 B1C1.90.00_0 B1C1.90.00_1" intLanes=":C1_6_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_14_0 :C1_14_1"/>
    <junction id=":C1_17_0" type="internal" x="656.63" y="419.61" incLanes=":C1_7_0 C2C1.292.67_0 C2C1.292.67_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0"/>
    <junction id=":C1_18_0" type="internal" x="648.95" y="429.19" incLanes=":C1_11_0 D1C1.90.00_0 D1C1.90.00_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_6_0 :C1_7_0 :C1_13_0 :C1_14_0 :C1_14_1"/>
    <junction id=":C1_19_0" type="internal" x="659.42" y="431.85" incLanes=":C1_14_0 C5C1.292.67_0 C5C1.292.67_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_4_1 :C1_6_0 :C1_9_0 :C1_9_1 :C1_11_0"/>
    <junction id=":C1_19_1" type="internal" x="656.08" y="440.94" incLanes=":C1_14_1 C5C1.292.67_0 C5C1.292.67_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_4_1 :C1_6_0 :C1_9_0 :C1_9_1 :C1_11_0"/>
    <junction id=":C2_16_0" type="internal" x="459.40" y="716.72" incLanes=":C2_3_0 B2C2.90.00_0 B2C2.90.00_1" intLanes=":C2_6_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_14_0 :C2_14_1"/>
    <junction id=":C2_17_0" type="internal" x="463.55" y="703.09" incLanes=":C2_7_0 C3C2.292.67_0 C3C2.292.67_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0"/>
    <junction id=":C2_18_0" type="internal" x="452.06" y="698.75" incLanes=":C2_11_0 D2C2.90.00_0 D2C2.90.00_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_6_0 :C2_7_0 :C2_13_0 :C2_14_0 :C2_14_1"/>
    <junction id=":C2_19_0" type="internal" x="452.77" y="709.53" incLanes=":C2_14_0 C1C2.292.67_0 C1C2.292.67_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_4_1 :C2_6_0 :C2_9_0 :C2_9_1 :C2_11_0"/>
    <junction id=":C2_19_1" type="internal" x="443.09" y="709.17" incLanes=":C2_14_1 C1C2.292.67_0 C1C2.292.67_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_4_1 :C2_6_0 :C2_9_0 :C2_9_1 :C2_11_0"/>
    <junction id=":C3_16_0" type="internal" x="134.28" y="607.05" incLanes=":C3_3_0 C4C3.292.67_0 C4C3.292.67_1" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_17_0" type="internal" x="134.86" y="594.79" incLanes=":C3_7_0 D3C3.90.00_0 D3C3.90.00_1" intLanes=":C3_2_0 :C3_3_0 :C3_9_0 :C3_10_0 :C3_10_1 :C3_12_0 :C3_13_0 :C3_13_1"/>
    <junction id=":C3_18_0" type="internal" x="124.81" y="598.80" incLanes=":C3_10_0 C2C3.292.67_0 C2C3.292.67_1" intLanes=":C3_0_0 :C3_0_1 :C3_2_0 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_18_1" type="internal" x="122.17" y="589.48" incLanes=":C3_10_1 C2C3.292.67_0 C2C3.292.67_1" intLanes=":C3_0_0 :C3_0_1 :C3_2_0 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_19_0" type="internal" x="120.03" y="607.32" incLanes=":C3_15_0 B3C3.90.00_0 B3C3.90.00_1" intLanes=":C3_2_0 :C3_3_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_9_0 :C3_10_0 :C3_10_1"/>
    <junction id=":C4_16_0" type="internal" x="123.85" y="264.23" incLanes=":C4_3_0 C5C4.292.67_0 C5C4.292.67_1" intLanes=":C4_5_0 :C4_5_1 :C4_7_0 :C4_8_0 :C4_9_0 :C4_13_0 :C4_13_1 :C4_15_0"/>
    <junction id=":C4_17_0" type="internal" x="135.69" y="260.98" incLanes=":C4_7_0 D4C4.90.00_0 D4C4.90.00_1" intLanes=":C4_2_0 :C4_3_0 :C4_9_0 :C4_10_0 :C4_10_1 :C4_12_0 :C4_13_0 :C4_13_1"/>
    <junction id=":C4_18_0" type="internal" x="128.78" y="252.68" incLanes=":C4_10_0 C3C4.292.67_0 C3C4.292.67_1" intLanes=":C4_0_0 :C4_0_1 :C4_2_0 :C4_5_0 :C4_5_1 :C4_7_0 :C4_13_0 :C4_13_1 :C4_15_0"/>
    <junction id=":C4_18_1" type="internal" x="136.83" y="247.28" incLanes=":C4_10_1 C3C4.292.67_0 C3C4.292.67_1" intLanes=":C4_0_0 :C4_0_1 :C4_2_0 :C4_5_0 :C4_5_1 :C4_7_0 :C4_13_0 :C4_13_1 :C4_15_0"/>
    <junction id=":C4_19_0" type="internal" x="119.20" y="250.76" incLanes=":C4_15_0 B4C4.90.00_0 B4C4.90.00_1" intLanes=":C4_2_0 :C4_3_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_9_0 :C4_10_0 :C4_10_1"/>
    <junction id=":C5_16_0" type="internal" x="459.19" y="149.49" incLanes=":C5_2_0 C4C5.292.67_0 C4C5.292.67_1" intLanes=":C5_5_0 :C5_5_1 :C5_7_0 :C5_8_0 :C5_8_1 :C5_10_0 :C5_13_0 :C5_13_1 :C5_15_0"/>
    <junction id=":C5_16_1" type="internal" x="466.80" y="155.47" incLanes=":C5_2_1 C4C5.292.67_0 C4C5.292.67_1" intLanes=":C5_5_0 :C5_5_1 :C5_7_0 :C5_8_0 :C5_8_1 :C5_10_0 :C5_13_0 :C5_13_1 :C5_15_0"/>
    <junction id=":C5_17_0" type="internal" x="458.05" y="139.79" incLanes=":C5_7_0 B5C5.90.00_0 B5C5.90.00_1" intLanes=":C5_1_0 :C5_2_0 :C5_2_1 :C5_10_0 :C5_11_0 :C5_12_0 :C5_13_0 :C5_13_1"/>
    <junction id=":C5_18_0" type="internal" x="446.68" y="148.37" incLanes=":C5_11_0 C1C5.292.67_0 C1C5.292.67_1" intLanes=":C5_0_0 :C5_1_0 :C5_5_0 :C5_5_1 :C5_7_0 :C5_13_0 :C5_13_1 :C5_15_0"/>
    <junction id=":C5_19_0" type="internal" x="453.43" y="158.63" incLanes=":C5_15_0 D5C5.90.00_0 D5C5.90.00_1" intLanes=":C5_1_0 :C5_2_0 :C5_2_1 :C5_4_0 :C5_5_0 :C5_5_1 :C5_10_0 :C5_11_0"/>

    <connection from="A1B1" to="A1B1.90.00" fromLane="0" toLane="0" via=":A1B1.90.00_0_0" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.90.00" fromLane="1" toLane="1" via=":A1B1.90.00_0_1" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.90.00" fromLane="1" toLane="2" via=":A1B1.90.00_0_2" dir="s" state="M"/>
    <connection from="A1B1.90.00" to="B1B5" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="A1B1.90.00" to="B1C1" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="A1B1.90.00" to="B1C1" fromLane="1" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="A1B1.90.00" to="B1B2" fromLane="2" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="A1B2" to="A1B2.90.00" fromLane="0" toLane="0" via=":A1B2.90.00_0_0" dir="s" state="M"/>
    <connection from="A1B2" to="A1B2.90.00" fromLane="1" toLane="1" via=":A1B2.90.00_0_1" dir="s" state="M"/>
    <connection from="A1B2" to="A1B2.90.00" fromLane="1" toLane="2" via=":A1B2.90.00_0_2" dir="s" state="M"/>
    <connection from="A1B2.90.00" to="B2B1" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="O"/>
    <connection from="A1B2.90.00" to="B2C2" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="O"/>
    <connection from="A1B2.90.00" to="B2C2" fromLane="1" toLane="1" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="A1B2.90.00" to="B2B3" fromLane="2" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="A1B3" to="A1B3.90.00" fromLane="0" toLane="0" via=":A1B3.90.00_0_0" dir="s" state="M"/>
    <connection from="A1B3" to="A1B3.90.00" fromLane="1" toLane="1" via=":A1B3.90.00_0_1" dir="s" state="M"/>
    <connection from="A1B3" to="A1B3.90.00" fromLane="1" toLane="2" via=":A1B3.90.00_0_2" dir="s" state="M"/>
    <connection from="A1B3.90.00" to="B3B2" fromLane="0" toLane="0" via=":B3_4_0" tl="B3" linkIndex="4" dir="r" state="O"/>
    <connection from="A1B3.90.00" to="B3C3" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="s" state="O"/>
    <connection from="A1B3.90.00" to="B3C3" fromLane="1" toLane="1" via=":B3_5_1" tl="B3" linkIndex="6" dir="s" state="O"/>
    <connection from="A1B3.90.00" to="B3B4" fromLane="2" toLane="1" via=":B3_7_0" tl="B3" linkIndex="7" dir="l" state="o"/>
    <connection from="A1B4" to="A1B4.90.00" fromLane="0" toLane="0" via=":A1B4.90.00_0_0" dir="s" state="M"/>
    <connection from="A1B4" to="A1B4.90.00" fromLane="1" toLane="1" via=":A1B4.90.00_0_1" dir="s" state="M"/>
    <connection from="A1B4" to="A1B4.90.00" fromLane="1" toLane="2" via=":A1B4.90.00_0_2" dir="s" state="M"/>
    <connection from="A1B4.90.00" to="B4B3" fromLane="0" toLane="0" via=":B4_4_0" tl="B4" linkIndex="4" dir="r" state="O"/>
    <connection from="A1B4.90.00" to="B4C4" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="s" state="O"/>
    <connection from="A1B4.90.00" to="B4C4" fromLane="1" toLane="1" via=":B4_5_1" tl="B4" linkIndex="6" dir="s" state="O"/>
    <connection from="A1B4.90.00" to="B4B5" fromLane="2" toLane="1" via=":B4_7_0" tl="B4" linkIndex="7" dir="l" state="o"/>
    <connection from="A1B5" to="A1B5.90.00" fromLane="0" toLane="0" via=":A1B5.90.00_0_0" dir="s" state="M"/>
    <connection from="A1B5" to="A1B5.90.00" fromLane="1" toLane="1" via=":A1B5.90.00_0_1" dir="s" state="M"/>
    <connection from="A1B5" to="A1B5.90.00" fromLane="1" toLane="2" via=":A1B5.90.00_0_2" dir="s" state="M"/>
    <connection from="A1B5.90.00" to="B5B4" fromLane="0" toLane="0" via=":B5_12_0" tl="B5" linkIndex="12" dir="r" state="O"/>
    <connection from="A1B5.90.00" to="B5C5" fromLane="0" toLane="0" via=":B5_13_0" tl="B5" linkIndex="13" dir="s" state="O"/>
    <connection from="A1B5.90.00" to="B5C5" fromLane="1" toLane="1" via=":B5_13_1" tl="B5" linkIndex="14" dir="s" state="O"/>
    <connection from="A1B5.90.00" to="B5B1" fromLane="2" toLane="1" via=":B5_15_0" tl="B5" linkIndex="15" dir="l" state="o"/>
    <connection from="B1A1" to="B1A1.90.00" fromLane="0" toLane="0" via=":B1A1.90.00_0_0" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.90.00" fromLane="1" toLane="1" via=":B1A1.90.00_0_1" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.90.00" fromLane="1" toLane="2" via=":B1A1.90.00_0_2" dir="s" state="M"/>
    <connection from="B1A1.90.00" to="A1B2" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="r" state="o"/>
    <connection from="B1A1.90.00" to="A1B3" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="R" state="o"/>
    <connection from="B1A1.90.00" to="A1B3" fromLane="1" toLane="1" via=":A1_6_1" tl="A1" linkIndex="7" dir="R" state="o"/>
    <connection from="B1A1.90.00" to="A1B4" fromLane="1" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="s" state="O"/>
    <connection from="B1A1.90.00" to="A1B4" fromLane="2" toLane="1" via=":A1_8_1" tl="A1" linkIndex="9" dir="s" state="O"/>
    <connection from="B1A1.90.00" to="A1B5" fromLane="2" toLane="1" via=":A1_10_0" tl="A1" linkIndex="10" dir="l" state="o"/>
    <connection from="B1B2" to="B1B2.116.34" fromLane="0" toLane="0" via=":B1B2.116.34_0_0" dir="s" state="M"/>
    <connection from="B1B2" to="B1B2.116.34" fromLane="1" toLane="1" via=":B1B2.116.34_0_1" dir="s" state="M"/>
    <connection from="B1B2" to="B1B2.116.34" fromLane="1" toLane="2" via=":B1B2.116.34_0_2" dir="s" state="M"/>
    <connection from="B1B2.116.34" to="B2C2" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="B1B2.116.34" to="B2C2" fromLane="1" toLane="1" via=":B2_4_1" tl="B2" linkIndex="5" dir="r" state="o"/>
    <connection from="B1B2.116.34" to="B2B3" fromLane="1" toLane="1" via=":B2_6_0" tl="B2" linkIndex="6" dir="L" state="o"/>
    <connection from="B1B2.116.34" to="B2A1" fromLane="2" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B5" to="B1B5.116.34" fromLane="0" toLane="0" via=":B1B5.116.34_0_0" dir="s" state="M"/>
    <connection from="B1B5" to="B1B5.116.34" fromLane="1" toLane="1" via=":B1B5.116.34_0_1" dir="s" state="M"/>
    <connection from="B1B5" to="B1B5.116.34" fromLane="1" toLane="2" via=":B1B5.116.34_0_2" dir="s" state="M"/>
    <connection from="B1B5.116.34" to="B5A1" fromLane="0" toLane="0" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B5.116.34" to="B5B4" fromLane="1" toLane="1" via=":B5_1_0" tl="B5" linkIndex="1" dir="R" state="o"/>
    <connection from="B1B5.116.34" to="B5C5" fromLane="1" toLane="0" via=":B5_2_0" tl="B5" linkIndex="2" dir="l" state="o"/>
    <connection from="B1B5.116.34" to="B5C5" fromLane="2" toLane="1" via=":B5_2_1" tl="B5" linkIndex="3" dir="l" state="o"/>
    <connection from="B1C1" to="B1C1.90.00" fromLane="0" toLane="0" via=":B1C1.90.00_0_0" dir="s" state="M"/>
    <connection from="B1C1" to="B1C1.90.00" fromLane="1" toLane="1" via=":B1C1.90.00_0_1" dir="s" state="M"/>
    <connection from="B1C1" to="B1C1.90.00" fromLane="1" toLane="2" via=":B1C1.90.00_0_2" dir="s" state="M"/>
    <connection from="B1C1.90.00" to="C1C5" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="B1C1.90.00" to="C1D1" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="B1C1.90.00" to="C1D1" fromLane="1" toLane="1" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="B1C1.90.00" to="C1C2" fromLane="2" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="B2A1" to="B2A1.90.00" fromLane="0" toLane="0" via=":B2A1.90.00_0_0" dir="s" state="M"/>
    <connection from="B2A1" to="B2A1.90.00" fromLane="1" toLane="1" via=":B2A1.90.00_0_1" dir="s" state="M"/>
    <connection from="B2A1" to="B2A1.90.00" fromLane="1" toLane="2" via=":B2A1.90.00_0_2" dir="s" state="M"/>
    <connection from="B2A1.90.00" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2A1.90.00" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="R" state="o"/>
    <connection from="B2A1.90.00" to="A1B5" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="s" state="o"/>
    <connection from="B2A1.90.00" to="A1B5" fromLane="1" toLane="1" via=":A1_2_1" tl="A1" linkIndex="3" dir="s" state="o"/>
    <connection from="B2A1.90.00" to="A1B1" fromLane="2" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="l" state="o"/>
    <connection from="B2B1" to="B2B1.116.34" fromLane="0" toLane="0" via=":B2B1.116.34_0_0" dir="s" state="M"/>
    <connection from="B2B1" to="B2B1.116.34" fromLane="1" toLane="1" via=":B2B1.116.34_0_1" dir="s" state="M"/>
    <connection from="B2B1" to="B2B1.116.34" fromLane="1" toLane="2" via=":B2B1.116.34_0_2" dir="s" state="M"/>
    <connection from="B2B1.116.34" to="B1A1" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="B2B1.116.34" to="B1B5" fromLane="1" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="R" state="o"/>
    <connection from="B2B1.116.34" to="B1C1" fromLane="1" toLane="0" via=":B1_14_0" tl="B1" linkIndex="14" dir="l" state="o"/>
    <connection from="B2B1.116.34" to="B1C1" fromLane="2" toLane="1" via=":B1_14_1" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2B3" to="B2B3.116.34" fromLane="0" toLane="0" via=":B2B3.116.34_0_0" dir="s" state="M"/>
    <connection from="B2B3" to="B2B3.116.34" fromLane="1" toLane="1" via=":B2B3.116.34_0_1" dir="s" state="M"/>
    <connection from="B2B3" to="B2B3.116.34" fromLane="1" toLane="2" via=":B2B3.116.34_0_2" dir="s" state="M"/>
    <connection from="B2B3.116.34" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B3.116.34" to="B3C3" fromLane="1" toLane="1" via=":B3_0_1" tl="B3" linkIndex="1" dir="r" state="o"/>
    <connection from="B2B3.116.34" to="B3B4" fromLane="1" toLane="1" via=":B3_2_0" tl="B3" linkIndex="2" dir="L" state="o"/>
    <connection from="B2B3.116.34" to="B3A1" fromLane="2" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="B2C2" to="B2C2.90.00" fromLane="0" toLane="0" via=":B2C2.90.00_0_0" dir="s" state="M"/>
    <connection from="B2C2" to="B2C2.90.00" fromLane="1" toLane="1" via=":B2C2.90.00_0_1" dir="s" state="M"/>
    <connection from="B2C2" to="B2C2.90.00" fromLane="1" toLane="2" via=":B2C2.90.00_0_2" dir="s" state="M"/>
    <connection from="B2C2.90.00" to="C2C1" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="O"/>
    <connection from="B2C2.90.00" to="C2D2" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="B2C2.90.00" to="C2D2" fromLane="1" toLane="1" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="O"/>
    <connection from="B2C2.90.00" to="C2C3" fromLane="2" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="B3A1" to="B3A1.90.00" fromLane="0" toLane="0" via=":B3A1.90.00_0_0" dir="s" state="M"/>
    <connection from="B3A1" to="B3A1.90.00" fromLane="1" toLane="1" via=":B3A1.90.00_0_1" dir="s" state="M"/>
    <connection from="B3A1" to="B3A1.90.00" fromLane="1" toLane="2" via=":B3A1.90.00_0_2" dir="s" state="M"/>
    <connection from="B3A1.90.00" to="A1B4" fromLane="0" toLane="0" via=":A1_23_0" tl="A1" linkIndex="23" dir="r" state="o"/>
    <connection from="B3A1.90.00" to="A1B5" fromLane="0" toLane="0" via=":A1_24_0" tl="A1" linkIndex="24" dir="R" state="o"/>
    <connection from="B3A1.90.00" to="A1B5" fromLane="1" toLane="1" via=":A1_24_1" tl="A1" linkIndex="25" dir="R" state="o"/>
    <connection from="B3A1.90.00" to="A1B1" fromLane="1" toLane="0" via=":A1_26_0" tl="A1" linkIndex="26" dir="s" state="o"/>
    <connection from="B3A1.90.00" to="A1B1" fromLane="2" toLane="1" via=":A1_26_1" tl="A1" linkIndex="27" dir="s" state="o"/>
    <connection from="B3A1.90.00" to="A1B2" fromLane="2" toLane="1" via=":A1_28_0" tl="A1" linkIndex="28" dir="l" state="o"/>
    <connection from="B3B2" to="B3B2.116.34" fromLane="0" toLane="0" via=":B3B2.116.34_0_0" dir="s" state="M"/>
    <connection from="B3B2" to="B3B2.116.34" fromLane="1" toLane="1" via=":B3B2.116.34_0_1" dir="s" state="M"/>
    <connection from="B3B2" to="B3B2.116.34" fromLane="1" toLane="2" via=":B3B2.116.34_0_2" dir="s" state="M"/>
    <connection from="B3B2.116.34" to="B2A1" fromLane="0" toLane="0" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="B3B2.116.34" to="B2B1" fromLane="1" toLane="1" via=":B2_13_0" tl="B2" linkIndex="13" dir="R" state="o"/>
    <connection from="B3B2.116.34" to="B2C2" fromLane="1" toLane="0" via=":B2_14_0" tl="B2" linkIndex="14" dir="l" state="o"/>
    <connection from="B3B2.116.34" to="B2C2" fromLane="2" toLane="1" via=":B2_14_1" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="B3B4" to="B3B4.116.34" fromLane="0" toLane="0" via=":B3B4.116.34_0_0" dir="s" state="M"/>
    <connection from="B3B4" to="B3B4.116.34" fromLane="1" toLane="1" via=":B3B4.116.34_0_1" dir="s" state="M"/>
    <connection from="B3B4" to="B3B4.116.34" fromLane="1" toLane="2" via=":B3B4.116.34_0_2" dir="s" state="M"/>
    <connection from="B3B4.116.34" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B4.116.34" to="B4C4" fromLane="1" toLane="1" via=":B4_0_1" tl="B4" linkIndex="1" dir="r" state="o"/>
    <connection from="B3B4.116.34" to="B4B5" fromLane="1" toLane="1" via=":B4_2_0" tl="B4" linkIndex="2" dir="L" state="o"/>
    <connection from="B3B4.116.34" to="B4A1" fromLane="2" toLane="1" via=":B4_3_0" tl="B4" linkIndex="3" dir="l" state="o"/>
    <connection from="B3C3" to="B3C3.90.00" fromLane="0" toLane="0" via=":B3C3.90.00_0_0" dir="s" state="M"/>
    <connection from="B3C3" to="B3C3.90.00" fromLane="1" toLane="1" via=":B3C3.90.00_0_1" dir="s" state="M"/>
    <connection from="B3C3" to="B3C3.90.00" fromLane="1" toLane="2" via=":B3C3.90.00_0_2" dir="s" state="M"/>
    <connection from="B3C3.90.00" to="C3C2" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="r" state="O"/>
    <connection from="B3C3.90.00" to="C3D3" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="s" state="O"/>
    <connection from="B3C3.90.00" to="C3D3" fromLane="1" toLane="1" via=":C3_5_1" tl="C3" linkIndex="6" dir="s" state="O"/>
    <connection from="B3C3.90.00" to="C3C4" fromLane="2" toLane="1" via=":C3_7_0" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="B4A1" to="B4A1.90.00" fromLane="0" toLane="0" via=":B4A1.90.00_0_0" dir="s" state="M"/>
    <connection from="B4A1" to="B4A1.90.00" fromLane="1" toLane="1" via=":B4A1.90.00_0_1" dir="s" state="M"/>
    <connection from="B4A1" to="B4A1.90.00" fromLane="1" toLane="2" via=":B4A1.90.00_0_2" dir="s" state="M"/>
    <connection from="B4A1.90.00" to="A1B5" fromLane="0" toLane="0" via=":A1_17_0" tl="A1" linkIndex="17" dir="r" state="O"/>
    <connection from="B4A1.90.00" to="A1B1" fromLane="0" toLane="0" via=":A1_18_0" tl="A1" linkIndex="18" dir="R" state="O"/>
    <connection from="B4A1.90.00" to="A1B1" fromLane="1" toLane="1" via=":A1_18_1" tl="A1" linkIndex="19" dir="R" state="O"/>
    <connection from="B4A1.90.00" to="A1B2" fromLane="1" toLane="0" via=":A1_20_0" tl="A1" linkIndex="20" dir="s" state="o"/>
    <connection from="B4A1.90.00" to="A1B2" fromLane="2" toLane="1" via=":A1_20_1" tl="A1" linkIndex="21" dir="s" state="o"/>
    <connection from="B4A1.90.00" to="A1B3" fromLane="2" toLane="1" via=":A1_22_0" tl="A1" linkIndex="22" dir="l" state="o"/>
    <connection from="B4B3" to="B4B3.116.34" fromLane="0" toLane="0" via=":B4B3.116.34_0_0" dir="s" state="M"/>
    <connection from="B4B3" to="B4B3.116.34" fromLane="1" toLane="1" via=":B4B3.116.34_0_1" dir="s" state="M"/>
    <connection from="B4B3" to="B4B3.116.34" fromLane="1" toLane="2" via=":B4B3.116.34_0_2" dir="s" state="M"/>
    <connection from="B4B3.116.34" to="B3A1" fromLane="0" toLane="0" via=":B3_8_0" tl="B3" linkIndex="8" dir="r" state="o"/>
    <connection from="B4B3.116.34" to="B3B2" fromLane="1" toLane="1" via=":B3_9_0" tl="B3" linkIndex="9" dir="R" state="o"/>
    <connection from="B4B3.116.34" to="B3C3" fromLane="1" toLane="0" via=":B3_10_0" tl="B3" linkIndex="10" dir="l" state="o"/>
    <connection from="B4B3.116.34" to="B3C3" fromLane="2" toLane="1" via=":B3_10_1" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="B4B5" to="B4B5.116.34" fromLane="0" toLane="0" via=":B4B5.116.34_0_0" dir="s" state="M"/>
    <connection from="B4B5" to="B4B5.116.34" fromLane="1" toLane="1" via=":B4B5.116.34_0_1" dir="s" state="M"/>
    <connection from="B4B5" to="B4B5.116.34" fromLane="1" toLane="2" via=":B4B5.116.34_0_2" dir="s" state="M"/>
    <connection from="B4B5.116.34" to="B5C5" fromLane="0" toLane="0" via=":B5_8_0" tl="B5" linkIndex="8" dir="r" state="o"/>
    <connection from="B4B5.116.34" to="B5C5" fromLane="1" toLane="1" via=":B5_8_1" tl="B5" linkIndex="9" dir="r" state="o"/>
    <connection from="B4B5.116.34" to="B5B1" fromLane="1" toLane="1" via=":B5_10_0" tl="B5" linkIndex="10" dir="L" state="o"/>
    <connection from="B4B5.116.34" to="B5A1" fromLane="2" toLane="1" via=":B5_11_0" tl="B5" linkIndex="11" dir="l" state="o"/>
    <connection from="B4C4" to="B4C4.90.00" fromLane="0" toLane="0" via=":B4C4.90.00_0_0" dir="s" state="M"/>
    <connection from="B4C4" to="B4C4.90.00" fromLane="1" toLane="1" via=":B4C4.90.00_0_1" dir="s" state="M"/>
    <connection from="B4C4" to="B4C4.90.00" fromLane="1" toLane="2" via=":B4C4.90.00_0_2" dir="s" state="M"/>
    <connection from="B4C4.90.00" to="C4C3" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="r" state="O"/>
    <connection from="B4C4.90.00" to="C4D4" fromLane="0" toLane="0" via=":C4_5_0" tl="C4" linkIndex="5" dir="s" state="O"/>
    <connection from="B4C4.90.00" to="C4D4" fromLane="1" toLane="1" via=":C4_5_1" tl="C4" linkIndex="6" dir="s" state="O"/>
    <connection from="B4C4.90.00" to="C4C5" fromLane="2" toLane="1" via=":C4_7_0" tl="C4" linkIndex="7" dir="l" state="o"/>
    <connection from="B5A1" to="B5A1.90.00" fromLane="0" toLane="0" via=":B5A1.90.00_0_0" dir="s" state="M"/>
    <connection from="B5A1" to="B5A1.90.00" fromLane="1" toLane="1" via=":B5A1.90.00_0_1" dir="s" state="M"/>
    <connection from="B5A1" to="B5A1.90.00" fromLane="1" toLane="2" via=":B5A1.90.00_0_2" dir="s" state="M"/>
    <connection from="B5A1.90.00" to="A1B1" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="r" state="o"/>
    <connection from="B5A1.90.00" to="A1B2" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="R" state="o"/>
    <connection from="B5A1.90.00" to="A1B2" fromLane="1" toLane="1" via=":A1_12_1" tl="A1" linkIndex="13" dir="R" state="o"/>
    <connection from="B5A1.90.00" to="A1B3" fromLane="1" toLane="0" via=":A1_14_0" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="B5A1.90.00" to="A1B3" fromLane="2" toLane="1" via=":A1_14_1" tl="A1" linkIndex="15" dir="s" state="o"/>
    <connection from="B5A1.90.00" to="A1B4" fromLane="2" toLane="1" via=":A1_16_0" tl="A1" linkIndex="16" dir="l" state="o"/>
    <connection from="B5B1" to="B5B1.116.34" fromLane="0" toLane="0" via=":B5B1.116.34_0_0" dir="s" state="M"/>
    <connection from="B5B1" to="B5B1.116.34" fromLane="1" toLane="1" via=":B5B1.116.34_0_1" dir="s" state="M"/>
    <connection from="B5B1" to="B5B1.116.34" fromLane="1" toLane="2" via=":B5B1.116.34_0_2" dir="s" state="M"/>
    <connection from="B5B1.116.34" to="B1C1" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="B5B1.116.34" to="B1C1" fromLane="1" toLane="1" via=":B1_4_1" tl="B1" linkIndex="5" dir="r" state="o"/>
    <connection from="B5B1.116.34" to="B1B2" fromLane="1" toLane="1" via=":B1_6_0" tl="B1" linkIndex="6" dir="L" state="o"/>
    <connection from="B5B1.116.34" to="B1A1" fromLane="2" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="B5B4" to="B5B4.116.34" fromLane="0" toLane="0" via=":B5B4.116.34_0_0" dir="s" state="M"/>
    <connection from="B5B4" to="B5B4.116.34" fromLane="1" toLane="1" via=":B5B4.116.34_0_1" dir="s" state="M"/>
    <connection from="B5B4" to="B5B4.116.34" fromLane="1" toLane="2" via=":B5B4.116.34_0_2" dir="s" state="M"/>
    <connection from="B5B4.116.34" to="B4A1" fromLane="0" toLane="0" via=":B4_8_0" tl="B4" linkIndex="8" dir="r" state="o"/>
    <connection from="B5B4.116.34" to="B4B3" fromLane="1" toLane="1" via=":B4_9_0" tl="B4" linkIndex="9" dir="R" state="o"/>
    <connection from="B5B4.116.34" to="B4C4" fromLane="1" toLane="0" via=":B4_10_0" tl="B4" linkIndex="10" dir="l" state="o"/>
    <connection from="B5B4.116.34" to="B4C4" fromLane="2" toLane="1" via=":B4_10_1" tl="B4" linkIndex="11" dir="l" state="o"/>
    <connection from="B5C5" to="B5C5.90.00" fromLane="0" toLane="0" via=":B5C5.90.00_0_0" dir="s" state="M"/>
    <connection from="B5C5" to="B5C5.90.00" fromLane="1" toLane="1" via=":B5C5.90.00_0_1" dir="s" state="M"/>
    <connection from="B5C5" to="B5C5.90.00" fromLane="1" toLane="2" via=":B5C5.90.00_0_2" dir="s" state="M"/>
    <connection from="B5C5.90.00" to="C5C4" fromLane="0" toLane="0" via=":C5_12_0" tl="C5" linkIndex="12" dir="r" state="O"/>
    <connection from="B5C5.90.00" to="C5D5" fromLane="0" toLane="0" via=":C5_13_0" tl="C5" linkIndex="13" dir="s" state="O"/>
    <connection from="B5C5.90.00" to="C5D5" fromLane="1" toLane="1" via=":C5_13_1" tl="C5" linkIndex="14" dir="s" state="O"/>
    <connection from="B5C5.90.00" to="C5C1" fromLane="2" toLane="1" via=":C5_15_0" tl="C5" linkIndex="15" dir="l" state="o"/>
    <connection from="C1B1" to="C1B1.90.00" fromLane="0" toLane="0" via=":C1B1.90.00_0_0" dir="s" state="M"/>
    <connection from="C1B1" to="C1B1.90.00" fromLane="1" toLane="1" via=":C1B1.90.00_0_1" dir="s" state="M"/>
    <connection from="C1B1" to="C1B1.90.00" fromLane="1" toLane="2" via=":C1B1.90.00_0_2" dir="s" state="M"/>
    <connection from="C1B1.90.00" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="C1B1.90.00" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="C1B1.90.00" to="B1A1" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="C1B1.90.00" to="B1B5" fromLane="2" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="C1C2" to="C1C2.292.67" fromLane="0" toLane="0" via=":C1C2.292.67_0_0" dir="s" state="M"/>
    <connection from="C1C2" to="C1C2.292.67" fromLane="1" toLane="1" via=":C1C2.292.67_0_1" dir="s" state="M"/>
    <connection from="C1C2" to="C1C2.292.67" fromLane="1" toLane="2" via=":C1C2.292.67_0_2" dir="s" state="M"/>
    <connection from="C1C2.292.67" to="C2D2" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="C1C2.292.67" to="C2D2" fromLane="1" toLane="1" via=":C2_4_1" tl="C2" linkIndex="5" dir="r" state="o"/>
    <connection from="C1C2.292.67" to="C2C3" fromLane="1" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="L" state="o"/>
    <connection from="C1C2.292.67" to="C2B2" fromLane="2" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C5" to="C1C5.292.67" fromLane="0" toLane="0" via=":C1C5.292.67_0_0" dir="s" state="M"/>
    <connection from="C1C5" to="C1C5.292.67" fromLane="1" toLane="1" via=":C1C5.292.67_0_1" dir="s" state="M"/>
    <connection from="C1C5" to="C1C5.292.67" fromLane="1" toLane="2" via=":C1C5.292.67_0_2" dir="s" state="M"/>
    <connection from="C1C5.292.67" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C5.292.67" to="C5C4" fromLane="1" toLane="1" via=":C5_1_0" tl="C5" linkIndex="1" dir="R" state="o"/>
    <connection from="C1C5.292.67" to="C5D5" fromLane="1" toLane="0" via=":C5_2_0" tl="C5" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C5.292.67" to="C5D5" fromLane="2" toLane="1" via=":C5_2_1" tl="C5" linkIndex="3" dir="l" state="o"/>
    <connection from="C2B2" to="C2B2.90.00" fromLane="0" toLane="0" via=":C2B2.90.00_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="C2B2.90.00" fromLane="1" toLane="1" via=":C2B2.90.00_0_1" dir="s" state="M"/>
    <connection from="C2B2" to="C2B2.90.00" fromLane="1" toLane="2" via=":C2B2.90.00_0_2" dir="s" state="M"/>
    <connection from="C2B2.90.00" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="C2B2.90.00" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="C2B2.90.00" to="B2A1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="C2B2.90.00" to="B2B1" fromLane="2" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C1" to="C2C1.292.67" fromLane="0" toLane="0" via=":C2C1.292.67_0_0" dir="s" state="M"/>
    <connection from="C2C1" to="C2C1.292.67" fromLane="1" toLane="1" via=":C2C1.292.67_0_1" dir="s" state="M"/>
    <connection from="C2C1" to="C2C1.292.67" fromLane="1" toLane="2" via=":C2C1.292.67_0_2" dir="s" state="M"/>
    <connection from="C2C1.292.67" to="C1B1" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="C2C1.292.67" to="C1C5" fromLane="1" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="R" state="o"/>
    <connection from="C2C1.292.67" to="C1D1" fromLane="1" toLane="0" via=":C1_14_0" tl="C1" linkIndex="14" dir="l" state="o"/>
    <connection from="C2C1.292.67" to="C1D1" fromLane="2" toLane="1" via=":C1_14_1" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="C2C3" to="C2C3.292.67" fromLane="0" toLane="0" via=":C2C3.292.67_0_0" dir="s" state="M"/>
    <connection from="C2C3" to="C2C3.292.67" fromLane="1" toLane="1" via=":C2C3.292.67_0_1" dir="s" state="M"/>
    <connection from="C2C3" to="C2C3.292.67" fromLane="1" toLane="2" via=":C2C3.292.67_0_2" dir="s" state="M"/>
    <connection from="C2C3.292.67" to="C3D3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C3.292.67" to="C3D3" fromLane="1" toLane="1" via=":C3_0_1" tl="C3" linkIndex="1" dir="r" state="o"/>
    <connection from="C2C3.292.67" to="C3C4" fromLane="1" toLane="1" via=":C3_2_0" tl="C3" linkIndex="2" dir="L" state="o"/>
    <connection from="C2C3.292.67" to="C3B3" fromLane="2" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C3B3" to="C3B3.90.00" fromLane="0" toLane="0" via=":C3B3.90.00_0_0" dir="s" state="M"/>
    <connection from="C3B3" to="C3B3.90.00" fromLane="1" toLane="1" via=":C3B3.90.00_0_1" dir="s" state="M"/>
    <connection from="C3B3" to="C3B3.90.00" fromLane="1" toLane="2" via=":C3B3.90.00_0_2" dir="s" state="M"/>
    <connection from="C3B3.90.00" to="B3B4" fromLane="0" toLane="0" via=":B3_12_0" tl="B3" linkIndex="12" dir="r" state="O"/>
    <connection from="C3B3.90.00" to="B3A1" fromLane="0" toLane="0" via=":B3_13_0" tl="B3" linkIndex="13" dir="s" state="O"/>
    <connection from="C3B3.90.00" to="B3A1" fromLane="1" toLane="1" via=":B3_13_1" tl="B3" linkIndex="14" dir="s" state="O"/>
    <connection from="C3B3.90.00" to="B3B2" fromLane="2" toLane="1" via=":B3_15_0" tl="B3" linkIndex="15" dir="l" state="o"/>
    <connection from="C3C2" to="C3C2.292.67" fromLane="0" toLane="0" via=":C3C2.292.67_0_0" dir="s" state="M"/>
    <connection from="C3C2" to="C3C2.292.67" fromLane="1" toLane="1" via=":C3C2.292.67_0_1" dir="s" state="M"/>
    <connection from="C3C2" to="C3C2.292.67" fromLane="1" toLane="2" via=":C3C2.292.67_0_2" dir="s" state="M"/>
    <connection from="C3C2.292.67" to="C2B2" fromLane="0" toLane="0" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="C3C2.292.67" to="C2C1" fromLane="1" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="R" state="o"/>
    <connection from="C3C2.292.67" to="C2D2" fromLane="1" toLane="0" via=":C2_14_0" tl="C2" linkIndex="14" dir="l" state="o"/>
    <connection from="C3C2.292.67" to="C2D2" fromLane="2" toLane="1" via=":C2_14_1" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="C3C4" to="C3C4.292.67" fromLane="0" toLane="0" via=":C3C4.292.67_0_0" dir="s" state="M"/>
    <connection from="C3C4" to="C3C4.292.67" fromLane="1" toLane="1" via=":C3C4.292.67_0_1" dir="s" state="M"/>
    <connection from="C3C4" to="C3C4.292.67" fromLane="1" toLane="2" via=":C3C4.292.67_0_2" dir="s" state="M"/>
    <connection from="C3C4.292.67" to="C4D4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C4.292.67" to="C4D4" fromLane="1" toLane="1" via=":C4_0_1" tl="C4" linkIndex="1" dir="r" state="o"/>
    <connection from="C3C4.292.67" to="C4C5" fromLane="1" toLane="1" via=":C4_2_0" tl="C4" linkIndex="2" dir="L" state="o"/>
    <connection from="C3C4.292.67" to="C4B4" fromLane="2" toLane="1" via=":C4_3_0" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="C4B4" to="C4B4.90.00" fromLane="0" toLane="0" via=":C4B4.90.00_0_0" dir="s" state="M"/>
    <connection from="C4B4" to="C4B4.90.00" fromLane="1" toLane="1" via=":C4B4.90.00_0_1" dir="s" state="M"/>
    <connection from="C4B4" to="C4B4.90.00" fromLane="1" toLane="2" via=":C4B4.90.00_0_2" dir="s" state="M"/>
    <connection from="C4B4.90.00" to="B4B5" fromLane="0" toLane="0" via=":B4_12_0" tl="B4" linkIndex="12" dir="r" state="O"/>
    <connection from="C4B4.90.00" to="B4A1" fromLane="0" toLane="0" via=":B4_13_0" tl="B4" linkIndex="13" dir="s" state="O"/>
    <connection from="C4B4.90.00" to="B4A1" fromLane="1" toLane="1" via=":B4_13_1" tl="B4" linkIndex="14" dir="s" state="O"/>
    <connection from="C4B4.90.00" to="B4B3" fromLane="2" toLane="1" via=":B4_15_0" tl="B4" linkIndex="15" dir="l" state="o"/>
    <connection from="C4C3" to="C4C3.292.67" fromLane="0" toLane="0" via=":C4C3.292.67_0_0" dir="s" state="M"/>
    <connection from="C4C3" to="C4C3.292.67" fromLane="1" toLane="1" via=":C4C3.292.67_0_1" dir="s" state="M"/>
    <connection from="C4C3" to="C4C3.292.67" fromLane="1" toLane="2" via=":C4C3.292.67_0_2" dir="s" state="M"/>
    <connection from="C4C3.292.67" to="C3B3" fromLane="0" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="r" state="o"/>
    <connection from="C4C3.292.67" to="C3C2" fromLane="1" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="R" state="o"/>
    <connection from="C4C3.292.67" to="C3D3" fromLane="1" toLane="0" via=":C3_10_0" tl="C3" linkIndex="10" dir="l" state="o"/>
    <connection from="C4C3.292.67" to="C3D3" fromLane="2" toLane="1" via=":C3_10_1" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="C4C5" to="C4C5.292.67" fromLane="0" toLane="0" via=":C4C5.292.67_0_0" dir="s" state="M"/>
    <connection from="C4C5" to="C4C5.292.67" fromLane="1" toLane="1" via=":C4C5.292.67_0_1" dir="s" state="M"/>
    <connection from="C4C5" to="C4C5.292.67" fromLane="1" toLane="2" via=":C4C5.292.67_0_2" dir="s" state="M"/>
    <connection from="C4C5.292.67" to="C5D5" fromLane="0" toLane="0" via=":C5_8_0" tl="C5" linkIndex="8" dir="r" state="o"/>
    <connection from="C4C5.292.67" to="C5D5" fromLane="1" toLane="1" via=":C5_8_1" tl="C5" linkIndex="9" dir="r" state="o"/>
    <connection from="C4C5.292.67" to="C5C1" fromLane="1" toLane="1" via=":C5_10_0" tl="C5" linkIndex="10" dir="L" state="o"/>
    <connection from="C4C5.292.67" to="C5B5" fromLane="2" toLane="1" via=":C5_11_0" tl="C5" linkIndex="11" dir="l" state="o"/>
    <connection from="C5B5" to="C5B5.90.00" fromLane="0" toLane="0" via=":C5B5.90.00_0_0" dir="s" state="M"/>
    <connection from="C5B5" to="C5B5.90.00" fromLane="1" toLane="1" via=":C5B5.90.00_0_1" dir="s" state="M"/>
    <connection from="C5B5" to="C5B5.90.00" fromLane="1" toLane="2" via=":C5B5.90.00_0_2" dir="s" state="M"/>
    <connection from="C5B5.90.00" to="B5B1" fromLane="0" toLane="0" via=":B5_4_0" tl="B5" linkIndex="4" dir="r" state="O"/>
    <connection from="C5B5.90.00" to="B5A1" fromLane="0" toLane="0" via=":B5_5_0" tl="B5" linkIndex="5" dir="s" state="O"/>
    <connection from="C5B5.90.00" to="B5A1" fromLane="1" toLane="1" via=":B5_5_1" tl="B5" linkIndex="6" dir="s" state="O"/>
    <connection from="C5B5.90.00" to="B5B4" fromLane="2" toLane="1" via=":B5_7_0" tl="B5" linkIndex="7" dir="l" state="o"/>
    <connection from="C5C1" to="C5C1.292.67" fromLane="0" toLane="0" via=":C5C1.292.67_0_0" dir="s" state="M"/>
    <connection from="C5C1" to="C5C1.292.67" fromLane="1" toLane="1" via=":C5C1.292.67_0_1" dir="s" state="M"/>
    <connection from="C5C1" to="C5C1.292.67" fromLane="1" toLane="2" via=":C5C1.292.67_0_2" dir="s" state="M"/>
    <connection from="C5C1.292.67" to="C1D1" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="C5C1.292.67" to="C1D1" fromLane="1" toLane="1" via=":C1_4_1" tl="C1" linkIndex="5" dir="r" state="o"/>
    <connection from="C5C1.292.67" to="C1C2" fromLane="1" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="L" state="o"/>
    <connection from="C5C1.292.67" to="C1B1" fromLane="2" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="C5C4" to="C5C4.292.67" fromLane="0" toLane="0" via=":C5C4.292.67_0_0" dir="s" state="M"/>
    <connection from="C5C4" to="C5C4.292.67" fromLane="1" toLane="1" via=":C5C4.292.67_0_1" dir="s" state="M"/>
    <connection from="C5C4" to="C5C4.292.67" fromLane="1" toLane="2" via=":C5C4.292.67_0_2" dir="s" state="M"/>
    <connection from="C5C4.292.67" to="C4B4" fromLane="0" toLane="0" via=":C4_8_0" tl="C4" linkIndex="8" dir="r" state="o"/>
    <connection from="C5C4.292.67" to="C4C3" fromLane="1" toLane="1" via=":C4_9_0" tl="C4" linkIndex="9" dir="R" state="o"/>
    <connection from="C5C4.292.67" to="C4D4" fromLane="1" toLane="0" via=":C4_10_0" tl="C4" linkIndex="10" dir="l" state="o"/>
    <connection from="C5C4.292.67" to="C4D4" fromLane="2" toLane="1" via=":C4_10_1" tl="C4" linkIndex="11" dir="l" state="o"/>
    <connection from="D1C1" to="D1C1.90.00" fromLane="0" toLane="0" via=":D1C1.90.00_0_0" dir="s" state="M"/>
    <connection from="D1C1" to="D1C1.90.00" fromLane="1" toLane="1" via=":D1C1.90.00_0_1" dir="s" state="M"/>
    <connection from="D1C1" to="D1C1.90.00" fromLane="1" toLane="2" via=":D1C1.90.00_0_2" dir="s" state="M"/>
    <connection from="D1C1.90.00" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="D1C1.90.00" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="D1C1.90.00" to="C1B1" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="D1C1.90.00" to="C1C5" fromLane="2" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2C2" to="D2C2.90.00" fromLane="0" toLane="0" via=":D2C2.90.00_0_0" dir="s" state="M"/>
    <connection from="D2C2" to="D2C2.90.00" fromLane="1" toLane="1" via=":D2C2.90.00_0_1" dir="s" state="M"/>
    <connection from="D2C2" to="D2C2.90.00" fromLane="1" toLane="2" via=":D2C2.90.00_0_2" dir="s" state="M"/>
    <connection from="D2C2.90.00" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="D2C2.90.00" to="C2B2" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="D2C2.90.00" to="C2B2" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="D2C2.90.00" to="C2C1" fromLane="2" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="D3C3" to="D3C3.90.00" fromLane="0" toLane="0" via=":D3C3.90.00_0_0" dir="s" state="M"/>
    <connection from="D3C3" to="D3C3.90.00" fromLane="1" toLane="1" via=":D3C3.90.00_0_1" dir="s" state="M"/>
    <connection from="D3C3" to="D3C3.90.00" fromLane="1" toLane="2" via=":D3C3.90.00_0_2" dir="s" state="M"/>
    <connection from="D3C3.90.00" to="C3C4" fromLane="0" toLane="0" via=":C3_12_0" tl="C3" linkIndex="12" dir="r" state="O"/>
    <connection from="D3C3.90.00" to="C3B3" fromLane="0" toLane="0" via=":C3_13_0" tl="C3" linkIndex="13" dir="s" state="O"/>
    <connection from="D3C3.90.00" to="C3B3" fromLane="1" toLane="1" via=":C3_13_1" tl="C3" linkIndex="14" dir="s" state="O"/>
    <connection from="D3C3.90.00" to="C3C2" fromLane="2" toLane="1" via=":C3_15_0" tl="C3" linkIndex="15" dir="l" state="o"/>
    <connection from="D4C4" to="D4C4.90.00" fromLane="0" toLane="0" via=":D4C4.90.00_0_0" dir="s" state="M"/>
    <connection from="D4C4" to="D4C4.90.00" fromLane="1" toLane="1" via=":D4C4.90.00_0_1" dir="s" state="M"/>
    <connection from="D4C4" to="D4C4.90.00" fromLane="1" toLane="2" via=":D4C4.90.00_0_2" dir="s" state="M"/>
    <connection from="D4C4.90.00" to="C4C5" fromLane="0" toLane="0" via=":C4_12_0" tl="C4" linkIndex="12" dir="r" state="O"/>
    <connection from="D4C4.90.00" to="C4B4" fromLane="0" toLane="0" via=":C4_13_0" tl="C4" linkIndex="13" dir="s" state="O"/>
    <connection from="D4C4.90.00" to="C4B4" fromLane="1" toLane="1" via=":C4_13_1" tl="C4" linkIndex="14" dir="s" state="O"/>
    <connection from="D4C4.90.00" to="C4C3" fromLane="2" toLane="1" via=":C4_15_0" tl="C4" linkIndex="15" dir="l" state="o"/>
    <connection from="D5C5" to="D5C5.90.00" fromLane="0" toLane="0" via=":D5C5.90.00_0_0" dir="s" state="M"/>
    <connection from="D5C5" to="D5C5.90.00" fromLane="1" toLane="1" via=":D5C5.90.00_0_1" dir="s" state="M"/>
    <connection from="D5C5" to="D5C5.90.00" fromLane="1" toLane="2" via=":D5C5.90.00_0_2" dir="s" state="M"/>
    <connection from="D5C5.90.00" to="C5C1" fromLane="0" toLane="0" via=":C5_4_0" tl="C5" linkIndex="4" dir="r" state="O"/>
    <connection from="D5C5.90.00" to="C5B5" fromLane="0" toLane="0" via=":C5_5_0" tl="C5" linkIndex="5" dir="s" state="O"/>
    <connection from="D5C5.90.00" to="C5B5" fromLane="1" toLane="1" via=":C5_5_1" tl="C5" linkIndex="6" dir="s" state="O"/>
    <connection from="D5C5.90.00" to="C5C4" fromLane="2" toLane="1" via=":C5_7_0" tl="C5" linkIndex="7" dir="l" state="o"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="1" via=":A1_29_0" dir="l" state="m"/>
    <connection from=":A1_29" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_5" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_6" to="A1B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_6" to="A1B3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_8" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_8" to="A1B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_10" to="A1B5" fromLane="0" toLane="1" via=":A1_30_0" dir="l" state="m"/>
    <connection from=":A1_30" to="A1B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_11" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_12" to="A1B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_12" to="A1B2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_14" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_14" to="A1B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_16" to="A1B4" fromLane="0" toLane="1" via=":A1_31_0" dir="l" state="m"/>
    <connection from=":A1_31" to="A1B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_17" to="A1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_18" to="A1B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_18" to="A1B1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_20" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_20" to="A1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_22" to="A1B3" fromLane="0" toLane="1" via=":A1_32_0" dir="l" state="m"/>
    <connection from=":A1_32" to="A1B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_23" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_24" to="A1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_24" to="A1B5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":A1_26" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_26" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_28" to="A1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1B1.90.00_0" to="A1B1.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1B1.90.00_0" to="A1B1.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1B1.90.00_0" to="A1B1.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1B2.90.00_0" to="A1B2.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1B2.90.00_0" to="A1B2.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1B2.90.00_0" to="A1B2.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1B3.90.00_0" to="A1B3.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1B3.90.00_0" to="A1B3.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1B3.90.00_0" to="A1B3.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1B4.90.00_0" to="A1B4.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1B4.90.00_0" to="A1B4.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1B4.90.00_0" to="A1B4.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1B5.90.00_0" to="A1B5.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1B5.90.00_0" to="A1B5.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1B5.90.00_0" to="A1B5.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1B5" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1C1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B1_6" to="B1B2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B1_7" to="B1A1" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1B5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B1_14" to="B1C1" fromLane="0" toLane="0" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_14" to="B1C1" fromLane="1" toLane="1" via=":B1_19_1" dir="l" state="m"/>
    <connection from=":B1_19" to="B1C1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B1A1.90.00_0" to="B1A1.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1A1.90.00_0" to="B1A1.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1A1.90.00_0" to="B1A1.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1B2.116.34_0" to="B1B2.116.34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B2.116.34_0" to="B1B2.116.34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1B2.116.34_0" to="B1B2.116.34" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1B5.116.34_0" to="B1B5.116.34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B5.116.34_0" to="B1B5.116.34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1B5.116.34_0" to="B1B5.116.34" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1C1.90.00_0" to="B1C1.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1C1.90.00_0" to="B1C1.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1C1.90.00_0" to="B1C1.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2C2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B2_6" to="B2B3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B2_7" to="B2A1" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2B1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B2_14" to="B2C2" fromLane="0" toLane="0" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_14" to="B2C2" fromLane="1" toLane="1" via=":B2_19_1" dir="l" state="m"/>
    <connection from=":B2_19" to="B2C2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B2A1.90.00_0" to="B2A1.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2A1.90.00_0" to="B2A1.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2A1.90.00_0" to="B2A1.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2B1.116.34_0" to="B2B1.116.34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2B1.116.34_0" to="B2B1.116.34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2B1.116.34_0" to="B2B1.116.34" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2B3.116.34_0" to="B2B3.116.34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2B3.116.34_0" to="B2B3.116.34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2B3.116.34_0" to="B2B3.116.34" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2C2.90.00_0" to="B2C2.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2C2.90.00_0" to="B2C2.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2C2.90.00_0" to="B2C2.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B3_2" to="B3B4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B3_3" to="B3A1" fromLane="0" toLane="1" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B4" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_8" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="0" via=":B3_18_0" dir="l" state="m"/>
    <connection from=":B3_18" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_10" to="B3C3" fromLane="1" toLane="1" via=":B3_18_1" dir="l" state="m"/>
    <connection from=":B3_18" to="B3C3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B3_12" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_13" to="B3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_13" to="B3A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_15" to="B3B2" fromLane="0" toLane="1" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3A1.90.00_0" to="B3A1.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3A1.90.00_0" to="B3A1.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3A1.90.00_0" to="B3A1.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3B2.116.34_0" to="B3B2.116.34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3B2.116.34_0" to="B3B2.116.34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3B2.116.34_0" to="B3B2.116.34" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3B4.116.34_0" to="B3B4.116.34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3B4.116.34_0" to="B3B4.116.34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3B4.116.34_0" to="B3B4.116.34" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3C3.90.00_0" to="B3C3.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3C3.90.00_0" to="B3C3.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3C3.90.00_0" to="B3C3.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B4_2" to="B4B5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B4_3" to="B4A1" fromLane="0" toLane="1" via=":B4_16_0" dir="l" state="m"/>
    <connection from=":B4_16" to="B4A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_4" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_5" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_7" to="B4B5" fromLane="0" toLane="1" via=":B4_17_0" dir="l" state="m"/>
    <connection from=":B4_17" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_8" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_9" to="B4B3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B4_10" to="B4C4" fromLane="0" toLane="0" via=":B4_18_0" dir="l" state="m"/>
    <connection from=":B4_18" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_10" to="B4C4" fromLane="1" toLane="1" via=":B4_18_1" dir="l" state="m"/>
    <connection from=":B4_18" to="B4C4" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B4_12" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_13" to="B4A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_13" to="B4A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_15" to="B4B3" fromLane="0" toLane="1" via=":B4_19_0" dir="l" state="m"/>
    <connection from=":B4_19" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4A1.90.00_0" to="B4A1.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4A1.90.00_0" to="B4A1.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4A1.90.00_0" to="B4A1.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B4B3.116.34_0" to="B4B3.116.34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4B3.116.34_0" to="B4B3.116.34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4B3.116.34_0" to="B4B3.116.34" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B4B5.116.34_0" to="B4B5.116.34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4B5.116.34_0" to="B4B5.116.34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4B5.116.34_0" to="B4B5.116.34" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B4C4.90.00_0" to="B4C4.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4C4.90.00_0" to="B4C4.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4C4.90.00_0" to="B4C4.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B5_0" to="B5A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B5_2" to="B5C5" fromLane="0" toLane="0" via=":B5_16_0" dir="l" state="m"/>
    <connection from=":B5_16" to="B5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_2" to="B5C5" fromLane="1" toLane="1" via=":B5_16_1" dir="l" state="m"/>
    <connection from=":B5_16" to="B5C5" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B5_4" to="B5B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_5" to="B5A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_5" to="B5A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_7" to="B5B4" fromLane="0" toLane="1" via=":B5_17_0" dir="l" state="m"/>
    <connection from=":B5_17" to="B5B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_8" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_8" to="B5C5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B5_10" to="B5B1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B5_11" to="B5A1" fromLane="0" toLane="1" via=":B5_18_0" dir="l" state="m"/>
    <connection from=":B5_18" to="B5A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_12" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_13" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_13" to="B5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_15" to="B5B1" fromLane="0" toLane="1" via=":B5_19_0" dir="l" state="m"/>
    <connection from=":B5_19" to="B5B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5A1.90.00_0" to="B5A1.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5A1.90.00_0" to="B5A1.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5A1.90.00_0" to="B5A1.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B5B1.116.34_0" to="B5B1.116.34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5B1.116.34_0" to="B5B1.116.34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5B1.116.34_0" to="B5B1.116.34" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B5B4.116.34_0" to="B5B4.116.34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5B4.116.34_0" to="B5B4.116.34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5B4.116.34_0" to="B5B4.116.34" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B5C5.90.00_0" to="B5C5.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5C5.90.00_0" to="B5C5.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5C5.90.00_0" to="B5C5.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C5" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_4" to="C1D1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C1_6" to="C1C2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C1_7" to="C1B1" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1C5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C1_14" to="C1D1" fromLane="0" toLane="0" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_14" to="C1D1" fromLane="1" toLane="1" via=":C1_19_1" dir="l" state="m"/>
    <connection from=":C1_19" to="C1D1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C1B1.90.00_0" to="C1B1.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1B1.90.00_0" to="C1B1.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1B1.90.00_0" to="C1B1.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1C2.292.67_0" to="C1C2.292.67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1C2.292.67_0" to="C1C2.292.67" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1C2.292.67_0" to="C1C2.292.67" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1C5.292.67_0" to="C1C5.292.67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1C5.292.67_0" to="C1C5.292.67" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1C5.292.67_0" to="C1C5.292.67" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_4" to="C2D2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C2_6" to="C2C3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C2_7" to="C2B2" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2C1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C2_14" to="C2D2" fromLane="0" toLane="0" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_14" to="C2D2" fromLane="1" toLane="1" via=":C2_19_1" dir="l" state="m"/>
    <connection from=":C2_19" to="C2D2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C2B2.90.00_0" to="C2B2.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2B2.90.00_0" to="C2B2.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2B2.90.00_0" to="C2B2.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2C1.292.67_0" to="C2C1.292.67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2C1.292.67_0" to="C2C1.292.67" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2C1.292.67_0" to="C2C1.292.67" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2C3.292.67_0" to="C2C3.292.67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2C3.292.67_0" to="C2C3.292.67" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2C3.292.67_0" to="C2C3.292.67" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C3_0" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_0" to="C3D3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C3_2" to="C3C4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C3_3" to="C3B3" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C4" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="0" via=":C3_18_0" dir="l" state="m"/>
    <connection from=":C3_18" to="C3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_10" to="C3D3" fromLane="1" toLane="1" via=":C3_18_1" dir="l" state="m"/>
    <connection from=":C3_18" to="C3D3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C3_12" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_13" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_13" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_15" to="C3C2" fromLane="0" toLane="1" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3B3.90.00_0" to="C3B3.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3B3.90.00_0" to="C3B3.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3B3.90.00_0" to="C3B3.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C3C2.292.67_0" to="C3C2.292.67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3C2.292.67_0" to="C3C2.292.67" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3C2.292.67_0" to="C3C2.292.67" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C3C4.292.67_0" to="C3C4.292.67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3C4.292.67_0" to="C3C4.292.67" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3C4.292.67_0" to="C3C4.292.67" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_0" to="C4D4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C4_2" to="C4C5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C4_3" to="C4B4" fromLane="0" toLane="1" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_4" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_5" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_5" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_7" to="C4C5" fromLane="0" toLane="1" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_8" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_9" to="C4C3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C4_10" to="C4D4" fromLane="0" toLane="0" via=":C4_18_0" dir="l" state="m"/>
    <connection from=":C4_18" to="C4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_10" to="C4D4" fromLane="1" toLane="1" via=":C4_18_1" dir="l" state="m"/>
    <connection from=":C4_18" to="C4D4" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C4_12" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_13" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_13" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_15" to="C4C3" fromLane="0" toLane="1" via=":C4_19_0" dir="l" state="m"/>
    <connection from=":C4_19" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4B4.90.00_0" to="C4B4.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4B4.90.00_0" to="C4B4.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4B4.90.00_0" to="C4B4.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C4C3.292.67_0" to="C4C3.292.67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4C3.292.67_0" to="C4C3.292.67" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4C3.292.67_0" to="C4C3.292.67" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C4C5.292.67_0" to="C4C5.292.67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4C5.292.67_0" to="C4C5.292.67" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4C5.292.67_0" to="C4C5.292.67" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C5_2" to="C5D5" fromLane="0" toLane="0" via=":C5_16_0" dir="l" state="m"/>
    <connection from=":C5_16" to="C5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_2" to="C5D5" fromLane="1" toLane="1" via=":C5_16_1" dir="l" state="m"/>
    <connection from=":C5_16" to="C5D5" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C5_4" to="C5C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_5" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_5" to="C5B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_7" to="C5C4" fromLane="0" toLane="1" via=":C5_17_0" dir="l" state="m"/>
    <connection from=":C5_17" to="C5C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_8" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_8" to="C5D5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C5_10" to="C5C1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C5_11" to="C5B5" fromLane="0" toLane="1" via=":C5_18_0" dir="l" state="m"/>
    <connection from=":C5_18" to="C5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_12" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_13" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_13" to="C5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_15" to="C5C1" fromLane="0" toLane="1" via=":C5_19_0" dir="l" state="m"/>
    <connection from=":C5_19" to="C5C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5B5.90.00_0" to="C5B5.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5B5.90.00_0" to="C5B5.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5B5.90.00_0" to="C5B5.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C5C1.292.67_0" to="C5C1.292.67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5C1.292.67_0" to="C5C1.292.67" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5C1.292.67_0" to="C5C1.292.67" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C5C4.292.67_0" to="C5C4.292.67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5C4.292.67_0" to="C5C4.292.67" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5C4.292.67_0" to="C5C4.292.67" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1C1.90.00_0" to="D1C1.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1C1.90.00_0" to="D1C1.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1C1.90.00_0" to="D1C1.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2C2.90.00_0" to="D2C2.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2C2.90.00_0" to="D2C2.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2C2.90.00_0" to="D2C2.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D3C3.90.00_0" to="D3C3.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3C3.90.00_0" to="D3C3.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3C3.90.00_0" to="D3C3.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D4C4.90.00_0" to="D4C4.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4C4.90.00_0" to="D4C4.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4C4.90.00_0" to="D4C4.90.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D5C5.90.00_0" to="D5C5.90.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5C5.90.00_0" to="D5C5.90.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5C5.90.00_0" to="D5C5.90.00" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
