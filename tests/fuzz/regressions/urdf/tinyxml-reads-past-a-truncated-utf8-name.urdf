<?xml veests. -->
<robot safetyname="two_link_arm">
  <[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[Y[[[[[[[[[[[[[[[[[[[Ûlink namion="1.0"½½½?>
ÿÿÿÿÿetokki ' e"/Øx<!m- A two-link arm for the REDsafetyname="two_inlk_arm">
  <[[[[[Y[[[[[[[[[[[[[[[[[[[Ûlink name="ion="1.0"?>
ÿÿÿÿÿetokki n-lrm forwh's' e"/Øx<!m- A two-link arm for the REDAME's example ande CLI tests.inkÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿxyz="1.1 50 0"/>
   < as<robot name="two_link_arm">
  <[[[[[[[[[[[[[[[[[[[[[[[[[[[[<[[[[[[[[[[[[[[[[[[0 0"/>
   < as  ms value="2.0"/>
      <nertia ie CLI  the CLI tests.inkÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ&lt;xyz="1.1 50 0"/>
   < as  ms value="2.0"/>
      <ner[¨¤¤¤¤¤¤er_arm">
 AME's example and the CLIÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿxyz="1.1 50 0"/>
   < as  ms value="2.0"/>
¤¤¤¤¤¤e[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[Y[[[[[[[[[[[[[[[[[[[Ûlink namion="1.0"½½½?>
ÿÿÿÿÿetokki ' e"/Øx<!m- A two-link arm for the REDsafetyname="two_inlk_arm">
  <[[[[[Y[[[[[[[[[[[[[[[[[[[Ûlink name="ion="1.0"?>
ÿÿÿÿÿetokki n-lrm forwh's' e"/Øx<!m- A two-link arm for the REDAME's example ande CLI tests.inkÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿxyz="1.1 50 0"/>
   < as<robot name="two_link_arm">
  <[[[[[[[[[[[[[[[[[[[[[[[[[[[[<[[[[[[[[[[[[[[[[[[0 0"/>
   < as  ms value="2.0"/>
      <nertia ie CLI  the CLI tests.inkÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ&lt;xyz="1.1 50 0"/>
   < as  ms value="2.0"/>
      <ner[¨¤¤¤¤¤¤er_arm">
 AME's example and the CLIÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿxyz="1.1 50 0"/>
   < as  ms value="2.0"/>
¤¤¤¤¤¤er_arm">
 AME's example and the CLIÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿxyz="1.1 50 0"/>
   < as  ms value="2.0"/>
      <nerme="two_link_arm">
  <[[[[[[[[[[[[[[[[[[[[[[[[[[[[<[[[[[[[[[[[[[[[[[[0 0"/>
   < as  ms value="2.0"/>
      <nertia ie CLI  the CLI tests.inkÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ<?xml version="1.0"->
<roboü name="twa">
  <link name=ass value="4.0"/>
 ;     ÿÿ&lt;xyz="1.1 50  AME's example and the CLIÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿxyz="1.1 50 0"/>
   < as  ms value="2.0"/>
      <nertia ie CLI tests. -->  ms value="2.0"/>
      <nertia ie CLI tests.->
or- <bot name="two_link_arm">
  <[[[[[[[[[[[[[ÿÿÿÿÿÿÿÿÿÿxyz="1.1 50 0"/>
   < as  ms value="2.0"/>
      <nertia ie CLI tests. -->tia ie CLI tests. -->  ms value="2.0"/>
      <nertia ie CLI tests.->
or- <bot name="two_link_arm">
  <[[[[[[[[[[[[[ÿÿÿÿÿÿÿÿÿÿxyz="1.1 50 0"/>
   < as  ms value="2.0"/>
      <nertia i    <nertia ie CLI tests. -->
<robot name="two_link_arm">
  <[[[[[[[[[[[[[[[[[[[[[[[[[[[[<[[[[[[[[[[[[[[[[[[[[[[[[¨¤¤¤¤¤¤er_arm">
 AME's example and the CLI tests.inkÿøÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ<?şÿÿôxn"bÿ[[[[[[[[[[[[[[[<[[[[[[[[[[[q[[[[[ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ&lt;xyz="1.1 50 0"/>
   < as  ms value="2.0"/>
      <ner[¨¤¤¤¤¤¤er_arm">
 AME's example and the CLIÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿxyz="1.1 50 0"/>
   < as  ms value="2.0"/>
¤¤¤¤¤¤er_arm">
 AME's example and the CLIÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿxyz="1.1 50 0"/>
   < as  ms value="2.0"/>
      <nertia ie CLI tests. -->  ms value="2.0"/>
      <nertia ie CLI tests.->
or- <bot name="two_link_arm">
  <[[[[[[[[[[[[[ÿÿÿÿÿÿÿÿÿÿxyz="1.1 50 0"/>
   < as  ms value="2.0"/>
      <nertia ie CLI tests. -->tia ie CLI tests. -->  ms value="2.0"/>
      <nertia ie CLI tests.->
or- <bot name="two_link_arm">
  <[[[[[[[[[[[[[ÿÿÿÿÿÿÿÿÿÿxyz="1.1 50 0"/>
   < as  ms value="2.0"/>
      <nertia i    <nertia ie CLI tests. -->
<robot name="two_link_arm">
  <[[[[[[[[[[[[[[[[[[[[[[[[[[[[<[[[[[[[[[[[[[[[[[[[[[[[[¨¤¤¤¤¤¤er_arm">
 AME's example and the CLI tests.inkÿøÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ<?şÿÿôxn"bÿ[[[[[[[[[[[[[[[<[[[[[[[[[[[q[[[[[[[[[[[[[¨¤¤¤¤¤¤er_arm">
 AMsE's exampleåi
ÿÿ anÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄ