"""What the tests share: scenarios and stations, records built in code, perception's ground truth."""
