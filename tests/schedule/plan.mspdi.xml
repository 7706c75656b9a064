<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<!-- Written by hand after the MSPDI schema: a project summary task (UID 0),
     a summary task (UID 1) over two tasks, links with lags in tenths of a
     minute, and a milestone. -->
<Project xmlns="http://schemas.microsoft.com/project">
  <Name>Haul road works</Name>
  <MinutesPerDay>480</MinutesPerDay>
  <Tasks>
    <Task>
      <UID>0</UID><ID>0</ID><Name>Haul road works</Name><OutlineLevel>0</OutlineLevel><Summary>1</Summary>
      <Duration>PT30H0M0S</Duration>
    </Task>
    <Task>
      <UID>1</UID><ID>1</ID><Name>Site preparation</Name><OutlineLevel>1</OutlineLevel><Summary>1</Summary>
      <Duration>PT4H0M0S</Duration>
    </Task>
    <Task>
      <UID>2</UID><ID>2</ID><Name>Survey</Name><OutlineLevel>2</OutlineLevel><Summary>0</Summary>
      <Duration>PT4H0M0S</Duration>
    </Task>
    <Task>
      <UID>3</UID><ID>3</ID><Name>Clearing</Name><OutlineLevel>2</OutlineLevel>
      <Duration>PT1H30M0S</Duration>
    </Task>
    <Task>
      <UID>4</UID><ID>4</ID><Name>Excavation</Name><OutlineLevel>1</OutlineLevel>
      <Duration>PT8H0M0S</Duration>
      <PredecessorLink>
        <PredecessorUID>1</PredecessorUID><Type>1</Type><LinkLag>300</LinkLag><LagFormat>7</LagFormat>
      </PredecessorLink>
    </Task>
    <Task>
      <UID>5</UID><ID>5</ID><Name>Foundations</Name><OutlineLevel>1</OutlineLevel>
      <Duration>PT16H0M0S</Duration>
      <PredecessorLink><PredecessorUID>4</PredecessorUID><Type>1</Type></PredecessorLink>
    </Task>
    <Task>
      <UID>6</UID><ID>6</ID><Name>Handover</Name><OutlineLevel>1</OutlineLevel><Milestone>1</Milestone>
      <Duration>PT0H0M0S</Duration>
      <PredecessorLink><PredecessorUID>5</PredecessorUID><Type>1</Type><LinkLag>600</LinkLag><LagFormat>5</LagFormat></PredecessorLink>
      <PredecessorLink><PredecessorUID>3</PredecessorUID><Type>1</Type><LinkLag>0</LinkLag><LagFormat>7</LagFormat></PredecessorLink>
    </Task>
  </Tasks>
</Project>
