<?xml version="1.0" encoding="UTF-8"?>
<testsuites tests="1" failures="0" disabled="0" errors="0" time="204.426" timestamp="2026-12-18T16:41:38.904" name="AllTests">
  <testsuite name="Haff3dLong" tests="1" failures="0" disabled="0" skipped="0" errors="0" time="204.426" timestamp="2026-12-18T16:41:38.904">
    <testcase name="CubeE07ExcessByHand" file="/work/wt-haff/tests/dem/test_haff3d.cpp" line="124" status="run" result="completed" time="204.412" timestamp="2026-12-18T16:41:38.904" classname="Haff3dLong">
      <properties>
        <property name="integrated_restitution" value="0.698720"/>
        <property name="replicas" value="4"/>
        <property name="particles" value="1728"/>
        <property name="ratio_at_1" value="1.016234"/>
        <property name="sd_at_1" value="0.011586"/>
        <property name="ratio_at_2" value="1.025065"/>
        <property name="sd_at_2" value="0.013038"/>
        <property name="ratio_at_3" value="1.020232"/>
        <property name="sd_at_3" value="0.010470"/>
        <property name="ratio_at_4" value="1.018094"/>
        <property name="sd_at_4" value="0.012975"/>
        <property name="ratio_at_5" value="1.023262"/>
        <property name="sd_at_5" value="0.010019"/>
        <property name="ratio_at_6" value="1.020218"/>
        <property name="sd_at_6" value="0.018792"/>
        <property name="ratio_at_7" value="1.022322"/>
        <property name="sd_at_7" value="0.021771"/>
        <property name="ratio_at_8" value="1.029148"/>
        <property name="sd_at_8" value="0.021873"/>
        <property name="ratio_at_9" value="1.024557"/>
        <property name="sd_at_9" value="0.030935"/>
        <property name="ratio_at_10" value="1.028881"/>
        <property name="sd_at_10" value="0.026764"/>
        <property name="ratio_at_11" value="1.025180"/>
        <property name="sd_at_11" value="0.024736"/>
        <property name="ratio_at_12" value="1.019171"/>
        <property name="sd_at_12" value="0.018486"/>
        <property name="ratio_at_13" value="1.020638"/>
        <property name="sd_at_13" value="0.018095"/>
        <property name="ratio_at_14" value="1.022497"/>
        <property name="sd_at_14" value="0.023788"/>
        <property name="ratio_at_15" value="1.028471"/>
        <property name="sd_at_15" value="0.022945"/>
        <property name="ratio_at_16" value="1.025384"/>
        <property name="sd_at_16" value="0.021182"/>
        <property name="ratio_at_17" value="1.026343"/>
        <property name="sd_at_17" value="0.014928"/>
        <property name="ratio_at_18" value="1.029433"/>
        <property name="sd_at_18" value="0.018656"/>
        <property name="ratio_at_19" value="1.025372"/>
        <property name="sd_at_19" value="0.013885"/>
        <property name="ratio_at_20" value="1.024657"/>
        <property name="sd_at_20" value="0.007987"/>
        <property name="worst" value="0.029433"/>
      </properties>
    </testcase>
  </testsuite>
</testsuites>
