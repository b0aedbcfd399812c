# ui: Qt Widgets
