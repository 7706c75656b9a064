<?xml version="1.0"?>
<Project xmlns="http://schemas.microsoft.com/project">
  <Tasks>
    <Task><UID>1</UID><Duration>PT1H0M0S</Duration>
  </Tasks>
</Project>
