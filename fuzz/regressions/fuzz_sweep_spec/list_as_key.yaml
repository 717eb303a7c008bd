? scenario: gap
gait: gap
paramter3]
