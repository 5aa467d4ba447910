<?xml version="1.0" encoding="UTF-8"?>
<testsuites tests="1" failures="0" disabled="0" errors="0" time="645.239" timestamp="2026-12-18T16:41:39.088" name="AllTests">
  <testsuite name="Haff3dLong" tests="1" failures="0" disabled="0" skipped="0" errors="0" time="645.23" timestamp="2026-12-18T16:41:39.098">
    <testcase name="CubeE09" file="/work/wt-haff/tests/dem/test_haff3d.cpp" line="114" status="run" result="completed" time="645.22" timestamp="2026-12-18T16:41:39.098" classname="Haff3dLong">
      <properties>
        <property name="integrated_restitution" value="0.899869"/>
        <property name="replicas" value="4"/>
        <property name="particles" value="1728"/>
        <property name="ratio_at_1" value="0.999837"/>
        <property name="sd_at_1" value="0.013858"/>
        <property name="ratio_at_2" value="0.998541"/>
        <property name="sd_at_2" value="0.014556"/>
        <property name="ratio_at_3" value="1.011632"/>
        <property name="sd_at_3" value="0.017989"/>
        <property name="ratio_at_4" value="1.014755"/>
        <property name="sd_at_4" value="0.017538"/>
        <property name="ratio_at_5" value="1.011759"/>
        <property name="sd_at_5" value="0.028162"/>
        <property name="ratio_at_6" value="1.014315"/>
        <property name="sd_at_6" value="0.010766"/>
        <property name="ratio_at_7" value="1.015103"/>
        <property name="sd_at_7" value="0.019220"/>
        <property name="ratio_at_8" value="1.011428"/>
        <property name="sd_at_8" value="0.011971"/>
        <property name="ratio_at_9" value="1.011290"/>
        <property name="sd_at_9" value="0.015051"/>
        <property name="ratio_at_10" value="1.013862"/>
        <property name="sd_at_10" value="0.014434"/>
        <property name="ratio_at_11" value="1.011792"/>
        <property name="sd_at_11" value="0.012411"/>
        <property name="ratio_at_12" value="1.010423"/>
        <property name="sd_at_12" value="0.010115"/>
        <property name="ratio_at_13" value="1.012114"/>
        <property name="sd_at_13" value="0.012289"/>
        <property name="ratio_at_14" value="1.013100"/>
        <property name="sd_at_14" value="0.011679"/>
        <property name="ratio_at_15" value="1.018555"/>
        <property name="sd_at_15" value="0.023626"/>
        <property name="ratio_at_16" value="1.015222"/>
        <property name="sd_at_16" value="0.016706"/>
        <property name="ratio_at_17" value="1.014258"/>
        <property name="sd_at_17" value="0.017249"/>
        <property name="ratio_at_18" value="1.015287"/>
        <property name="sd_at_18" value="0.012479"/>
        <property name="ratio_at_19" value="1.017805"/>
        <property name="sd_at_19" value="0.009893"/>
        <property name="ratio_at_20" value="1.015154"/>
        <property name="sd_at_20" value="0.007400"/>
        <property name="worst" value="0.018555"/>
      </properties>
    </testcase>
  </testsuite>
</testsuites>
