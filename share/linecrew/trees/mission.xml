<?xml version="1.0" encoding="UTF-8"?>
<!--
  linecrew default mission tree: the Agent Behavior Manager of one UAV (paper Figs. 4-6).
  Leaves are registered by linecrew::agent::AgentBehaviorManager; the blackboard keys
  ({place}, {step_start}, ...) are written by the agent before every tick. See docs/agent.md.
  A custom tree may reuse these leaves; it must end each step with CompleteStep and fall back
  to ReportStepFailure when a step cannot be done.
-->
<root BTCPP_format="4" main_tree_to_execute="MainTree">

  <!-- Fig. 4: Main Tree -->
  <BehaviorTree ID="MainTree">
    <ReactiveFallback name="Main">
      <!-- Emergency protocol (critical battery, planner link lost): straight home. -->
      <ReactiveSequence name="EmergencyBranch">
        <IsEmergency/>
        <SubTree ID="GoHomeTree" _autoremap="true"/>
      </ReactiveSequence>
      <!-- The mission is over: back to the station. -->
      <ReactiveSequence name="MissionOverBranch">
        <IsMissionOver/>
        <SubTree ID="GoHomeTree" _autoremap="true"/>
      </ReactiveSequence>
      <!-- Enough battery: drop a wrong tool, then unless idle run the next task. -->
      <ReactiveSequence name="WorkBranch">
        <IsBatteryEnough/>
        <SubTree ID="DropToolTree" _autoremap="true"/>
        <Inverter name="NotIdle">
          <IsIdle/>
        </Inverter>
        <Fallback name="NextTask">
          <Sequence name="InspectBranch">
            <IsTaskInspect/>
            <SubTree ID="InspectTree" _autoremap="true"/>
            <CompleteStep name="CompleteInspect"/>
          </Sequence>
          <Sequence name="MonitorBranch">
            <IsTaskMonitor/>
            <SubTree ID="MonitorTree" _autoremap="true"/>
            <CompleteStep name="CompleteMonitor"/>
          </Sequence>
          <Sequence name="DeliverBranch">
            <IsTaskDeliver/>
            <SubTree ID="DeliverToolTree" _autoremap="true"/>
            <CompleteStep name="CompleteDeliver"/>
          </Sequence>
          <Sequence name="RechargeBranch">
            <IsTaskRecharge/>
            <SubTree ID="RechargeTree" _autoremap="true"/>
            <CompleteStep name="CompleteRecharge"/>
          </Sequence>
          <Sequence name="WaitBranch">
            <IsTaskWait/>
            <SubTree ID="WaitTree" _autoremap="true"/>
            <CompleteStep name="CompleteWait"/>
          </Sequence>
          <Sequence name="PickToolBranch">
            <IsTaskPickTool/>
            <SubTree ID="PickToolTree" _autoremap="true"/>
            <CompleteStep name="CompletePickTool"/>
          </Sequence>
          <Sequence name="DropToolBranch">
            <IsTaskDropTool/>
            <SubTree ID="DropToolStepTree" _autoremap="true"/>
            <CompleteStep name="CompleteDropTool"/>
          </Sequence>
          <!-- Reached only when the current step's subtree failed: report it, move on. -->
          <ReportStepFailure/>
        </Fallback>
      </ReactiveSequence>
      <!-- Low battery or nothing to do: recharge unless full. -->
      <SubTree ID="RechargeTree" _autoremap="true"/>
    </ReactiveFallback>
  </BehaviorTree>

  <!-- Fig. 5: Drop Tool Tree (the agent's own decision: a wrong or unneeded tool). -->
  <BehaviorTree ID="DropToolTree">
    <Fallback name="DropToolIfNeeded">
      <Inverter name="NoToolToDrop">
        <NeedToDropTool tool="{drop_tool}" depot="{drop_depot}"/>
      </Inverter>
      <!-- Not in the plan: only when the queue keeps its reserve and its time. Else keep it. -->
      <Inverter name="DropDetourTooCostly">
        <CanAffordToolDetour name="CanAffordDropDetour" target="{drop_depot}" on_time="true"/>
      </Inverter>
      <Sequence name="DropUnneededTool">
        <Fallback name="ReachDropDepot">
          <IsNearDepot name="IsNearDropDepot" target="{drop_depot}"/>
          <GoTo name="GoToDropDepot" target="{drop_depot}"/>
        </Fallback>
        <DropTool name="DropWrongTool" tool="{drop_tool}"/>
      </Sequence>
      <!-- Counted, still a failure: after a few the agent keeps the tool for this step. -->
      <NoteToolDropFailure/>
    </Fallback>
  </BehaviorTree>

  <!-- Fig. 6: task subtrees. -->
  <BehaviorTree ID="InspectTree">
    <Sequence name="Inspect">
      <Fallback name="ReachWaypoint">
        <IsNearWaypoint target="{place}"/>
        <GoTo name="GoToWaypoint" target="{place}" arrive_by="{step_start}"/>
      </Fallback>
      <WaitUntil name="HoverUntilInspectStart" time="{step_start}"/>
      <TakeImage target="{place}" duration="{step_length}"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="MonitorTree">
    <Sequence name="Monitor">
      <Fallback name="ReachViewpoint">
        <IsNearPlace name="IsNearViewpoint" target="{place}"/>
        <GoTo name="GoToViewpoint" target="{place}" arrive_by="{step_start}"/>
      </Fallback>
      <WaitUntil name="HoverUntilMonitorStart" time="{step_start}"/>
      <MonitorWorker worker="{worker}" target="{place}" until="{step_end}"
                     length="{step_length}"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="DeliverToolTree">
    <Sequence name="Deliver">
      <Fallback name="EnsureTool">
        <HasTool tool="{task_tool}"/>
        <Sequence name="FetchTool">
          <!-- Not in the plan: a fetch the queue's reserve cannot pay for fails the step. -->
          <CanAffordToolDetour name="CanAffordToolFetch" target="{tool_depot}"/>
          <Fallback name="ReachToolDepot">
            <IsNearDepot name="IsNearToolDepot" target="{tool_depot}"/>
            <GoTo name="GoToToolDepot" target="{tool_depot}"/>
          </Fallback>
          <PickTool name="PickDeliveryTool" tool="{task_tool}"/>
        </Sequence>
      </Fallback>
      <Fallback name="ReachWorker">
        <IsNearWorker target="{place}"/>
        <GoTo name="GoToWorker" target="{place}" arrive_by="{step_start}"/>
      </Fallback>
      <WaitUntil name="HoverUntilDeliveryStart" time="{step_start}"/>
      <DeliverTool tool="{task_tool}" worker="{worker}" duration="{step_length}" target="{place}"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="RechargeTree">
    <Fallback name="RechargeUnlessFull">
      <!-- Full where the plan recharges: nothing to do. Full elsewhere, the plan still counts
           on a full battery there, so the UAV goes and tops up. -->
      <Sequence name="FullAtChargingSpot">
        <IsNearChargingSpot name="IsAtChargingSpot" target="{charging_spot}"/>
        <IsBatteryFull/>
      </Sequence>
      <!-- The station is beyond what is left in the battery: land where it is. -->
      <Sequence name="LandShortOfChargingSpot">
        <IsStationOutOfReach name="IsChargingSpotOutOfReach" target="{charging_spot}"/>
        <LandAtOnce name="LandBeforeChargingSpot"/>
      </Sequence>
      <Sequence name="Recharge">
        <Fallback name="ReachChargingSpot">
          <IsNearChargingSpot target="{charging_spot}"/>
          <GoTo name="GoToChargingSpot" target="{charging_spot}"/>
        </Fallback>
        <LandAndRecharge station="{charging_station}"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>

  <!-- Wait (the seed system never implemented it): go there, land if at a station, wait. -->
  <BehaviorTree ID="WaitTree">
    <Sequence name="Wait">
      <Fallback name="ReachWaitPlace">
        <IsNearPlace name="IsNearWaitPlace" target="{place}"/>
        <GoTo name="GoToWaitPlace" target="{place}" arrive_by="{step_start}"/>
      </Fallback>
      <Fallback name="LandIfAtStation">
        <Inverter name="HoverWait">
          <IsLandedWait/>
        </Inverter>
        <IsLanded name="IsLandedForWait"/>
        <LandAndRecharge name="LandForWait" station="{station}" until="{step_end}"/>
      </Fallback>
      <WaitUntil name="WaitUntilStepEnd" time="{step_end}"/>
    </Sequence>
  </BehaviorTree>

  <!-- Queue steps pick_tool / drop_tool at the depot the planner chose. -->
  <BehaviorTree ID="PickToolTree">
    <Sequence name="PickToolStep">
      <Fallback name="ReachPickDepot">
        <IsNearDepot name="IsNearPickDepot" target="{place}"/>
        <GoTo name="GoToPickDepot" target="{place}" arrive_by="{step_start}"/>
      </Fallback>
      <PickTool name="PickPlannedTool" tool="{task_tool}"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="DropToolStepTree">
    <Sequence name="DropToolStep">
      <Fallback name="ReachDropStepDepot">
        <IsNearDepot name="IsNearDropStepDepot" target="{place}"/>
        <GoTo name="GoToDropStepDepot" target="{place}" arrive_by="{step_start}"/>
      </Fallback>
      <DropTool name="DropPlannedTool" tool="{task_tool}"/>
    </Sequence>
  </BehaviorTree>

  <!-- Mission over / emergency: home station (the nearest), landed; where it is when out of reach. -->
  <BehaviorTree ID="GoHomeTree">
    <Fallback name="GoHomeOrLand">
      <Sequence name="LandShortOfHome">
        <IsStationOutOfReach name="IsHomeOutOfReach" target="{home}"/>
        <LandAtOnce name="LandBeforeHome"/>
      </Sequence>
      <Sequence name="GoHome">
        <Fallback name="ReachHome">
          <IsNearStation name="IsNearHomeStation" target="{home}"/>
          <GoTo name="GoToHomeStation" target="{home}"/>
        </Fallback>
        <Fallback name="LandAtHome">
          <IsLanded name="IsLandedAtHome"/>
          <LandAndRecharge name="LandAtHomeStation" station="{home_station}"/>
        </Fallback>
      </Sequence>
    </Fallback>
  </BehaviorTree>

</root>
