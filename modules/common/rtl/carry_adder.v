// W + W -> W + 1 bits, unsigned: one carry-chain adder. A tree of these keeps each addition an
// adder of its own under hierarchical synthesis (-noflatten), mapped to the ALM's arithmetic
// mode; flattened, Yosys' alumacc merges a whole tree into one multi-operand sum and maps it as a
// tree of LUT full adders, about 1.5x the ALUTs (470 against 305 on a line of 31 pixels).
`default_nettype none
module carry_adder #(
    parameter integer W = 8
) (
    input  wire [W-1:0] a,
    input  wire [W-1:0] b,
    output wire [W:0]   s
);
    assign s = a + b;
endmodule
`default_nettype wire
