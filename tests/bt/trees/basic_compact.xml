<?xml version="1.0" encoding="UTF-8"?>
<!-- Tutorial style 1: leaves and controls written by their type (compact form). -->
<root BTCPP_format="4" main_tree_to_execute="FetchParcel">
  <BehaviorTree ID="FetchParcel">
    <Sequence name="fetch">
      <IsDockFree name="dock_free"/>
      <ApproachDock name="approach"/>
      <Fallback name="grab_or_retry">
        <GrabParcel name="grab"/>
        <RetryUntilSuccessful num_attempts="2">
          <RegripParcel name="regrip"/>
        </RetryUntilSuccessful>
      </Fallback>
      <Inverter><IsParcelDamaged name="damaged"/></Inverter>
    </Sequence>
  </BehaviorTree>
</root>
